problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.3
  step_height_m: 0.05
  step_time_s: 0.4
  num_knots: 11
  refined_end_intervals: 2
  collocation: lobatto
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
    cold_start: auto
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    banded_stage_mu_init: 1.0e-07
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 19
solve_time_s: 10.434478421004314
dynamics_time_s: 2.8383394399425015
cost:
  total: 4298.215040595522
  torque: 4190.789199154548
  posture: 107.42584144097344
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.047941146838156e-08
    stance_foot_height_m: 8.04675805363142e-08
    rod_closure_m: 7.029399284874671e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.800200329853983e-08
    average_torso_yaw_rad: 2.828987773496861e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.3956784407422865e-12
    touchdown_foot_height_m: 6.025041576762646e-13
    impact_velocity_xy_mps: 1.8562127963167585e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.523847880160247e-13
  worst_violation: 2.828987773496861e-07
  forward_simulation:
    pelvis_deviation_m: 5.3453380853710165e-08
    swing_foot_deviation_m: 2.6909879726357873e-06
    forward_sim_deviation_m: 2.6909879726357873e-06
    integrator_steps: 113
  forward_sim_deviation_m: 2.6909879726357873e-06
  periodicity_residual: 4.031082356803495e-09
  dynamics_residual_N: 0.06562417235448947
  pair:
    periodicity_a_to_b: 3.840121776121919e-09
    periodicity_b_to_a: 4.031082356803495e-09
    average_sagittal_velocity_mps: -0.40000000000000036
    average_lateral_velocity_mps: 0.30000000000000016
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_30_h_p0_05
step_cost:
  total: 4424.893695507916
  torque: 4314.826047745694
  posture: 110.06764776222204
problem_key: 7059d54be9ca4cd6
