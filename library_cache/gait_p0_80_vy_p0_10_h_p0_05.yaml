problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.1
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
iterations: 14
solve_time_s: 13.401358736002294
dynamics_time_s: 4.717169086972717
cost:
  total: 4448.0106089803685
  torque: 4307.312162269996
  posture: 140.69844671037208
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.5251775088303008e-06
    stance_foot_height_m: 1.2480107383847083e-06
    rod_closure_m: 2.1426871388285917e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1188220816321818e-05
    average_torso_yaw_rad: 6.022810758281316e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.7035084979253396e-11
    touchdown_foot_height_m: 1.7451387557265718e-12
    impact_velocity_xy_mps: 2.215588823517578e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.728750807065808e-14
  worst_violation: 1.1188220816321818e-05
  forward_simulation:
    pelvis_deviation_m: 1.0235307103610851e-05
    swing_foot_deviation_m: 4.075492139908588e-05
    forward_sim_deviation_m: 4.075492139908588e-05
    integrator_steps: 101
  forward_sim_deviation_m: 4.075492139908588e-05
  periodicity_residual: 2.541479604545316e-08
  dynamics_residual_N: 0.49878688058574916
  pair:
    periodicity_a_to_b: 2.1605884636954897e-08
    periodicity_b_to_a: 2.541479604545316e-08
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: 0.09999999999999998
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_m0_10_h_p0_05
step_cost:
  total: 4456.494541844134
  torque: 4317.739153045346
  posture: 138.755388798788
problem_key: 1f9df7d08ce1c24e
