problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.2
  step_height_m: 0.0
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
iterations: 48
solve_time_s: 32.79980556000373
dynamics_time_s: 9.315408465037763
cost:
  total: 3913.6493473513688
  torque: 3766.3058459745635
  posture: 147.3435013768052
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.130235524672175e-06
    stance_foot_height_m: 8.751161550760167e-07
    rod_closure_m: 1.4836387673966556e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0921193752313456e-05
    average_torso_yaw_rad: 4.825562843313157e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.872613874564792e-13
    touchdown_foot_height_m: 7.713135685705197e-13
    impact_velocity_xy_mps: 5.684341886080802e-14
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.9539925233402755e-14
  worst_violation: 1.0921193752313456e-05
  forward_simulation:
    pelvis_deviation_m: 9.350665511596502e-06
    swing_foot_deviation_m: 0.00012970710748070626
    forward_sim_deviation_m: 0.00012970710748070626
    integrator_steps: 103
  forward_sim_deviation_m: 0.00012970710748070626
  periodicity_residual: 1.0595856839712425e-06
  dynamics_residual_N: 0.44738945114793083
  pair:
    periodicity_a_to_b: 2.3982972607861086e-08
    periodicity_b_to_a: 1.0595856839712425e-06
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: -0.19999999999999993
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_20
step_cost:
  total: 3863.351565929206
  torque: 3718.834748167872
  posture: 144.51681776133415
problem_key: 450e294d92eed6d4
