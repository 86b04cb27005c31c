problem:
  speed_mps: -0.5
  lateral_speed_mps: -0.3
  step_height_m: -0.05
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
iterations: 12
solve_time_s: 2.9788283800007775
dynamics_time_s: 0.8301787670643535
cost:
  total: 4104.737974480958
  torque: 3954.1333977109607
  posture: 150.60457676999684
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.9706247908638526e-06
    stance_foot_height_m: 1.3475464742743193e-06
    rod_closure_m: 2.0334767203422643e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5098788876832475e-05
    average_torso_yaw_rad: 2.0481294090834296e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4009520847891386e-11
    touchdown_foot_height_m: 2.0136184386565503e-12
    impact_velocity_xy_mps: 3.1519231669108194e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.993605777301127e-15
  worst_violation: 1.5098788876832475e-05
  forward_simulation:
    pelvis_deviation_m: 1.7334350152250236e-05
    swing_foot_deviation_m: 0.00018883479445388438
    forward_sim_deviation_m: 0.00018883479445388438
    integrator_steps: 99
  forward_sim_deviation_m: 0.00018883479445388438
  periodicity_residual: 2.5555854535341815e-07
  dynamics_residual_N: 0.5157210949527489
  pair:
    periodicity_a_to_b: 8.291291011576496e-08
    periodicity_b_to_a: 2.5555854535341815e-07
    average_sagittal_velocity_mps: -0.49999999999999933
    average_lateral_velocity_mps: -0.3000000000000004
    average_sagittal_velocity_error_mps: 6.661338147750939e-16
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_p0_30_h_m0_05
step_cost:
  total: 4173.386038278752
  torque: 4024.0564781924577
  posture: 149.32956008629415
problem_key: 82fa0099cbbee117
