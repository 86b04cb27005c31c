problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.2
  step_height_m: 0.05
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
iterations: 8
solve_time_s: 3.7543167080002604
dynamics_time_s: 0.9431375400163233
cost:
  total: 4289.170357570434
  torque: 4208.270575954412
  posture: 80.89978161602244
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.693236507353425e-06
    stance_foot_height_m: 1.102946475463329e-06
    rod_closure_m: 1.904463253765698e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.563687147164904e-06
    average_torso_yaw_rad: 3.2693303891255347e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.38295401831375e-10
    touchdown_foot_height_m: 1.3088238826064469e-11
    impact_velocity_xy_mps: 1.2179997787263586e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.028244321967577e-12
  worst_violation: 9.563687147164904e-06
  forward_simulation:
    pelvis_deviation_m: 1.2782491783222281e-05
    swing_foot_deviation_m: 8.841002427275773e-05
    forward_sim_deviation_m: 8.841002427275773e-05
    integrator_steps: 101
  forward_sim_deviation_m: 8.841002427275773e-05
  periodicity_residual: 1.768694057879827e-08
  dynamics_residual_N: 0.27513484357844575
  pair:
    periodicity_a_to_b: 1.494713219862831e-08
    periodicity_b_to_a: 1.768694057879827e-08
    average_sagittal_velocity_mps: 0.20000000000000073
    average_lateral_velocity_mps: 0.20000000000000007
    average_sagittal_velocity_error_mps: 7.216449660063518e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_20_h_p0_05
step_cost:
  total: 4377.799909199845
  torque: 4295.947677379434
  posture: 81.85223182041139
problem_key: 0dbdc6628b421490
