problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.1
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
iterations: 87
solve_time_s: 45.22133431400289
dynamics_time_s: 15.963122041932365
cost:
  total: 4615.775364663366
  torque: 4542.096860732548
  posture: 73.6785039308188
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.205547433230872e-06
    stance_foot_height_m: 1.5160726481236453e-06
    rod_closure_m: 2.660562881118267e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0988778210300566e-05
    average_torso_yaw_rad: 3.546040132007739e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.6327346952698966e-12
    touchdown_foot_height_m: 5.840883332552949e-13
    impact_velocity_xy_mps: 5.073519620917011e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.684341886080802e-14
  worst_violation: 1.0988778210300566e-05
  forward_simulation:
    pelvis_deviation_m: 1.9609798679437014e-05
    swing_foot_deviation_m: 0.00014438078102337526
    forward_sim_deviation_m: 0.00014438078102337526
    integrator_steps: 101
  forward_sim_deviation_m: 0.00014438078102337526
  periodicity_residual: 2.178972891009323e-08
  dynamics_residual_N: 0.2264821072931733
  pair:
    periodicity_a_to_b: 1.8485897257392025e-08
    periodicity_b_to_a: 2.178972891009323e-08
    average_sagittal_velocity_mps: 6.938893903907228e-17
    average_lateral_velocity_mps: -0.10000000000000009
    average_sagittal_velocity_error_mps: 6.938893903907228e-17
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_p0_10_h_p0_10
step_cost:
  total: 4577.848123589423
  torque: 4504.4550430736435
  posture: 73.39308051577952
problem_key: 8cd421047440b221
