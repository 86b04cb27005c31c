problem:
  speed_mps: -0.8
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
iterations: 18
solve_time_s: 16.17454040899611
dynamics_time_s: 5.593088613029977
cost:
  total: 4214.6872781129305
  torque: 4040.2753879635643
  posture: 174.41189014936631
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.7273220290641165e-06
    stance_foot_height_m: 1.8427327476422395e-06
    rod_closure_m: 1.465759735808092e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1246316168747277e-05
    average_torso_yaw_rad: 4.555206636110837e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.8039261012502646e-11
    touchdown_foot_height_m: 3.8840111682425515e-12
    impact_velocity_xy_mps: 2.079010574806972e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.6851411639181606e-14
  worst_violation: 1.1246316168747277e-05
  forward_simulation:
    pelvis_deviation_m: 1.1096338937349663e-05
    swing_foot_deviation_m: 0.00012718964743986804
    forward_sim_deviation_m: 0.00012718964743986804
    integrator_steps: 100
  forward_sim_deviation_m: 0.00012718964743986804
  periodicity_residual: 1.2958052629796768e-06
  dynamics_residual_N: 0.44949422684415197
  pair:
    periodicity_a_to_b: 2.2275773892133088e-08
    periodicity_b_to_a: 1.2958052629796768e-06
    average_sagittal_velocity_mps: -0.8000000000000004
    average_lateral_velocity_mps: -0.2999999999999996
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_30_h_m0_05
step_cost:
  total: 4258.372472032322
  torque: 4084.3687569414706
  posture: 174.00371509085133
problem_key: 9b6bd4d102f60757
