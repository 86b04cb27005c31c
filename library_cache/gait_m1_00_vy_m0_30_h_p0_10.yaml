problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.3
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
iterations: 33
solve_time_s: 30.048065190996567
dynamics_time_s: 8.080575693020364
cost:
  total: 4988.396338122062
  torque: 4814.3144961394555
  posture: 174.08184198260744
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.5441633177275547e-06
    stance_foot_height_m: 2.5441752817892405e-06
    rod_closure_m: 3.3191716042324515e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.0711945260686872e-05
    average_torso_yaw_rad: 1.8158160924744773e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.531718999309508e-11
    touchdown_foot_height_m: 4.9333176432853065e-12
    impact_velocity_xy_mps: 1.6917335587951499e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.241229341530925e-13
  worst_violation: 2.0711945260686872e-05
  forward_simulation:
    pelvis_deviation_m: 2.3192415432653736e-05
    swing_foot_deviation_m: 0.00025129346814758454
    forward_sim_deviation_m: 0.00025129346814758454
    integrator_steps: 105
  forward_sim_deviation_m: 0.00025129346814758454
  periodicity_residual: 5.032385807623996e-06
  dynamics_residual_N: 0.41765536028532324
  pair:
    periodicity_a_to_b: 2.7160443449858462e-08
    periodicity_b_to_a: 5.032385807623996e-06
    average_sagittal_velocity_mps: -0.9999999999999998
    average_lateral_velocity_mps: -0.29999999999999977
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_30_h_p0_10
step_cost:
  total: 4898.493587006233
  torque: 4731.582094079629
  posture: 166.91149292660367
problem_key: c37f7d0356d3d12b
