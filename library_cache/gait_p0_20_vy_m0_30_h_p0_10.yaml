problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.3
  step_height_m: 0.1
  step_time_s: 0.4
  num_knots: 18
  refined_end_intervals: 2
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  foot_distance_margin_m: 0.0001
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
  lift_off_pitch_rate: true
  swing_pitch_rate: false
  stance_width_m: 0.27
  solver:
    name: ipopt
    hessian: exact
    compiled: true
    exact_mu_init: 0.0001
    cold_start: touchdown_first
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 7
solve_time_s: 3.335188869998092
dynamics_time_s: 0.8279594210180221
cost:
  total: 4853.986516289571
  torque: 4737.720646771797
  posture: 116.26586951777506
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 6.52247448613974e-06
    stance_foot_height_m: 1.6787566137210774e-06
    rod_closure_m: 2.4159796385703203e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2528737098185676e-05
    average_torso_yaw_rad: 4.190180779445069e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.220592582952889e-11
    touchdown_foot_height_m: 8.721773303577152e-12
    impact_velocity_xy_mps: 2.521017283818594e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.638778084929072e-12
  worst_violation: 1.2528737098185676e-05
  forward_simulation:
    pelvis_deviation_m: 2.0730488216068633e-05
    swing_foot_deviation_m: 0.00015716573706284385
    forward_sim_deviation_m: 0.00015716573706284385
    integrator_steps: 101
  forward_sim_deviation_m: 0.00015716573706284385
  periodicity_residual: 1.6723893159209524e-08
  dynamics_residual_N: 0.38406029652852425
  pair:
    periodicity_a_to_b: 1.6723893159209524e-08
    periodicity_b_to_a: 1.508537161853951e-08
    average_sagittal_velocity_mps: 0.20000000000000256
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 2.55351295663786e-15
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_30_h_p0_10
step_cost:
  total: 4684.318473581216
  torque: 4569.977656397726
  posture: 114.34081718348972
problem_key: cac4713e010ddfef
