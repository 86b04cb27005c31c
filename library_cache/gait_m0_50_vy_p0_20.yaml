problem:
  speed_mps: -0.5
  lateral_speed_mps: 0.2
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
iterations: 18
solve_time_s: 4.503528022003593
dynamics_time_s: 1.228891408041818
cost:
  total: 3764.193128562409
  torque: 3632.157256011552
  posture: 132.03587255085733
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6143845193439255e-06
    stance_foot_height_m: 5.017234258053449e-07
    rod_closure_m: 1.6331558327919993e-10
    friction_cone_N: 1.6207431412084397e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.001354216869613e-05
    average_torso_yaw_rad: 3.12464028137888e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1573561582165811e-11
    touchdown_foot_height_m: 1.0981632270201658e-12
    impact_velocity_xy_mps: 3.183356356295519e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-15
  worst_violation: 1.001354216869613e-05
  forward_simulation:
    pelvis_deviation_m: 9.04880597253577e-06
    swing_foot_deviation_m: 0.00010460876694333336
    forward_sim_deviation_m: 0.00010460876694333336
    integrator_steps: 101
  forward_sim_deviation_m: 0.00010460876694333336
  periodicity_residual: 2.7389881152029005e-07
  dynamics_residual_N: 0.1945734574689304
  pair:
    periodicity_a_to_b: 2.7389881152029005e-07
    periodicity_b_to_a: 4.7842797168407e-08
    average_sagittal_velocity_mps: -0.5000000000000001
    average_lateral_velocity_mps: 0.19999999999999993
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_m0_20
step_cost:
  total: 3799.8861482995335
  torque: 3664.5099600094522
  posture: 135.37618829008107
problem_key: 2ec9658238bc5bd6
