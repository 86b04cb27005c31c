problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.1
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
iterations: 10
solve_time_s: 7.317754580995825
dynamics_time_s: 1.9678780689937412
cost:
  total: 4615.82916428037
  torque: 4475.742746933825
  posture: 140.08641734654407
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.2947484307894728e-06
    stance_foot_height_m: 1.3858065925284602e-06
    rod_closure_m: 1.622088019459511e-10
    friction_cone_N: 1.551020479688935e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.026666778741978e-05
    average_torso_yaw_rad: 4.835150227227268e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.9624470585463745e-11
    touchdown_foot_height_m: 4.539646436541034e-12
    impact_velocity_xy_mps: 7.309641780750553e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0158540675320182e-12
  worst_violation: 1.026666778741978e-05
  forward_simulation:
    pelvis_deviation_m: 6.781964945652371e-06
    swing_foot_deviation_m: 4.121412105160519e-05
    forward_sim_deviation_m: 4.121412105160519e-05
    integrator_steps: 102
  forward_sim_deviation_m: 4.121412105160519e-05
  periodicity_residual: 2.7640953303986748e-08
  dynamics_residual_N: 0.432963065846355
  pair:
    periodicity_a_to_b: 2.7640953303986748e-08
    periodicity_b_to_a: 2.301803214699305e-08
    average_sagittal_velocity_mps: 0.7999999999999996
    average_lateral_velocity_mps: -0.09999999999999845
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 1.5543122344752192e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_p0_10_h_m0_10
step_cost:
  total: 4646.5466008492385
  torque: 4503.561487938987
  posture: 142.9851129102521
problem_key: 96b567010158800b
