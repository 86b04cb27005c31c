problem:
  speed_mps: 0.5
  lateral_speed_mps: -0.2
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
iterations: 16
solve_time_s: 4.111704341004952
dynamics_time_s: 1.117116585985059
cost:
  total: 3841.328510127361
  torque: 3709.729510023363
  posture: 131.59900010399767
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4452172454475507e-06
    stance_foot_height_m: 8.346651048929399e-07
    rod_closure_m: 1.5439172162956538e-10
    friction_cone_N: 4.196795514979206e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.948153144171632e-06
    average_torso_yaw_rad: 3.652250207494302e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.232124756354205e-11
    touchdown_foot_height_m: 3.121052027932336e-12
    impact_velocity_xy_mps: 3.314418618033388e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.2661872378648695e-12
  worst_violation: 9.948153144171632e-06
  forward_simulation:
    pelvis_deviation_m: 9.460897100329267e-06
    swing_foot_deviation_m: 6.15691404505112e-05
    forward_sim_deviation_m: 6.15691404505112e-05
    integrator_steps: 100
  forward_sim_deviation_m: 6.15691404505112e-05
  periodicity_residual: 3.629828326801032e-08
  dynamics_residual_N: 0.5069698081838823
  pair:
    periodicity_a_to_b: 3.629828326801032e-08
    periodicity_b_to_a: 2.2772295604767123e-08
    average_sagittal_velocity_mps: 0.5000000000000007
    average_lateral_velocity_mps: -0.1999999999999999
    average_sagittal_velocity_error_mps: 6.661338147750939e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_p0_20
step_cost:
  total: 3843.798445348321
  torque: 3707.6663461118774
  posture: 136.13209923644348
problem_key: 13ff2f41b105f737
