problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.2
  step_height_m: -0.1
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
solve_time_s: 7.747965153001132
dynamics_time_s: 2.050180588987132
cost:
  total: 4344.742996662671
  torque: 4189.941370805702
  posture: 154.80162585696897
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.2935156525905054e-06
    stance_foot_height_m: 2.293515747382735e-06
    rod_closure_m: 1.246599490301037e-10
    friction_cone_N: 2.1975788151165533e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0293439968314388e-05
    average_torso_yaw_rad: 3.738321951139451e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.701029044317638e-12
    touchdown_foot_height_m: 1.2787687575510631e-12
    impact_velocity_xy_mps: 1.3619425032196375e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.138112157965224e-13
  worst_violation: 1.0293439968314388e-05
  forward_simulation:
    pelvis_deviation_m: 9.340432868463181e-06
    swing_foot_deviation_m: 9.580414392071663e-05
    forward_sim_deviation_m: 9.580414392071663e-05
    integrator_steps: 99
  forward_sim_deviation_m: 9.580414392071663e-05
  periodicity_residual: 1.2001726856780692e-07
  dynamics_residual_N: 0.18171218341455742
  pair:
    periodicity_a_to_b: 1.2001726856780692e-07
    periodicity_b_to_a: 2.3775952540106005e-08
    average_sagittal_velocity_mps: -0.6000000000000001
    average_lateral_velocity_mps: 0.19999999999999993
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_20_h_m0_10
step_cost:
  total: 4316.6718730879265
  torque: 4161.083683421373
  posture: 155.58818966655363
problem_key: 883f515346c94c8e
