problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.3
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
iterations: 21
solve_time_s: 11.797669853993284
dynamics_time_s: 3.7538015700265532
cost:
  total: 4838.321693979146
  torque: 4665.886283679476
  posture: 172.43541029966957
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.3377462408529235e-06
    stance_foot_height_m: 2.629580377326579e-06
    rod_closure_m: 4.956812738043936e-10
    friction_cone_N: 1.3402139148841454e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.6243592393233e-05
    average_torso_yaw_rad: 4.4912759420605644e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.9159024004820994e-11
    touchdown_foot_height_m: 2.718297809067849e-12
    impact_velocity_xy_mps: 8.357134428926827e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.4868995751603507e-14
  worst_violation: 1.6243592393233e-05
  forward_simulation:
    pelvis_deviation_m: 2.4919081474237397e-05
    swing_foot_deviation_m: 0.0003211152916482727
    forward_sim_deviation_m: 0.0003211152916482727
    integrator_steps: 102
  forward_sim_deviation_m: 0.0003211152916482727
  periodicity_residual: 2.0068152760677194e-06
  dynamics_residual_N: 0.48503576798442793
  pair:
    periodicity_a_to_b: 2.0068152760677194e-06
    periodicity_b_to_a: 2.3506371737980203e-08
    average_sagittal_velocity_mps: -0.7999999999999999
    average_lateral_velocity_mps: 0.3000000000000005
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 4.996003610813204e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_30_h_p0_10
step_cost:
  total: 4921.684153490472
  torque: 4742.5087369317325
  posture: 179.17541655873953
problem_key: 6fd9db3641211ebf
