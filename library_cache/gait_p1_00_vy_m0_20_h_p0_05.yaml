problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.2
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
iterations: 12
solve_time_s: 5.007353665001574
dynamics_time_s: 1.7288264730159426
cost:
  total: 4661.241077309326
  torque: 4501.33393835324
  posture: 159.90713895608607
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4633454803330013e-06
    stance_foot_height_m: 1.8065164225158914e-06
    rod_closure_m: 2.24902207968114e-10
    friction_cone_N: 5.274479817751925e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1158005283175673e-05
    average_torso_yaw_rad: 6.461473415955016e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.144755994882199e-11
    touchdown_foot_height_m: 4.9688239633916e-12
    impact_velocity_xy_mps: 3.2609063019273243e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.2071233729548112e-13
  worst_violation: 1.1158005283175673e-05
  forward_simulation:
    pelvis_deviation_m: 1.1435004134102477e-05
    swing_foot_deviation_m: 7.464357446424139e-05
    forward_sim_deviation_m: 7.464357446424139e-05
    integrator_steps: 101
  forward_sim_deviation_m: 7.464357446424139e-05
  periodicity_residual: 2.7746989150756463e-08
  dynamics_residual_N: 0.6873181396677026
  pair:
    periodicity_a_to_b: 2.7746989150756463e-08
    periodicity_b_to_a: 2.139707255821577e-08
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: -0.2000000000000001
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_20_h_p0_05
step_cost:
  total: 4639.057473338884
  torque: 4475.814265372513
  posture: 163.24320796637122
problem_key: 74eb27fee56a94d9
