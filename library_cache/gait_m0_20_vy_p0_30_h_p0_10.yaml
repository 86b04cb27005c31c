problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.3
  step_height_m: 0.1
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
iterations: 10
solve_time_s: 4.461414453006
dynamics_time_s: 1.146456227012095
cost:
  total: 4808.246798532045
  torque: 4694.1570585805675
  posture: 114.08973995147716
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.588890880456557e-08
    stance_foot_height_m: 8.589971411954167e-08
    rod_closure_m: 1.2078926747705054e-10
    friction_cone_N: 2.9217165115827606e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.382370752309803e-08
    average_torso_yaw_rad: 3.5943479295892124e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.243283397690676e-11
    touchdown_foot_height_m: 2.5903723610554152e-12
    impact_velocity_xy_mps: 3.207289902412702e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0391687510491465e-13
  worst_violation: 3.5943479295892124e-07
  forward_simulation:
    pelvis_deviation_m: 1.02863180379164e-07
    swing_foot_deviation_m: 3.303239728708666e-06
    forward_sim_deviation_m: 3.303239728708666e-06
    integrator_steps: 113
  forward_sim_deviation_m: 3.303239728708666e-06
  periodicity_residual: 3.886226673799342e-09
  dynamics_residual_N: 0.06879370025194476
  pair:
    periodicity_a_to_b: 3.886226673799342e-09
    periodicity_b_to_a: 3.759402122938127e-09
    average_sagittal_velocity_mps: -0.20000000000000004
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_30_h_p0_10
step_cost:
  total: 4973.411253467956
  torque: 4858.280748857929
  posture: 115.1305046100266
problem_key: de0a63f27bea5651
