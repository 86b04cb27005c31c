problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.3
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
iterations: 15
solve_time_s: 15.370021592003468
dynamics_time_s: 4.5346626799946534
cost:
  total: 4410.222842634993
  torque: 4241.035695238053
  posture: 169.18714739693976
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.1515676537918758e-06
    stance_foot_height_m: 1.7549623803764236e-06
    rod_closure_m: 3.593003672364148e-10
    friction_cone_N: 2.906690184094232e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3629623960931647e-05
    average_torso_yaw_rad: 4.5305004001984766e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.725181714586993e-11
    touchdown_foot_height_m: 4.673247899766864e-12
    impact_velocity_xy_mps: 4.474365929846291e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.6356694604601216e-13
  worst_violation: 1.3629623960931647e-05
  forward_simulation:
    pelvis_deviation_m: 1.875162070234414e-05
    swing_foot_deviation_m: 0.0002624516503820912
    forward_sim_deviation_m: 0.0002624516503820912
    integrator_steps: 101
  forward_sim_deviation_m: 0.0002624516503820912
  periodicity_residual: 3.3012739375504196e-07
  dynamics_residual_N: 0.4896188648312503
  pair:
    periodicity_a_to_b: 3.3012739375504196e-07
    periodicity_b_to_a: 2.29015079122874e-08
    average_sagittal_velocity_mps: -0.8000000000000004
    average_lateral_velocity_mps: 0.30000000000000016
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_30_h_p0_05
step_cost:
  total: 4492.178945135913
  torque: 4317.29936391985
  posture: 174.8795812160626
problem_key: cbe908eea5fe98a8
