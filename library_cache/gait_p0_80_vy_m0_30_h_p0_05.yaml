problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.3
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
solve_time_s: 6.046699508005986
dynamics_time_s: 1.7827372399988235
cost:
  total: 4532.222179558284
  torque: 4356.326660376617
  posture: 175.89551918166603
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.7533862042433688e-06
    stance_foot_height_m: 1.6190710072708225e-06
    rod_closure_m: 1.9853285682103206e-10
    friction_cone_N: 9.56886387564363e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1159118930835179e-05
    average_torso_yaw_rad: 5.729688863458354e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.7055550959277387e-10
    touchdown_foot_height_m: 2.7073857045145644e-11
    impact_velocity_xy_mps: 4.4456216485855293e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.122569035620472e-13
  worst_violation: 1.1159118930835179e-05
  forward_simulation:
    pelvis_deviation_m: 1.192864693692813e-05
    swing_foot_deviation_m: 8.190927220003164e-05
    forward_sim_deviation_m: 8.190927220003164e-05
    integrator_steps: 101
  forward_sim_deviation_m: 8.190927220003164e-05
  periodicity_residual: 3.4535530435420014e-08
  dynamics_residual_N: 0.6625865876173407
  pair:
    periodicity_a_to_b: 3.4535530435420014e-08
    periodicity_b_to_a: 1.978168207017461e-08
    average_sagittal_velocity_mps: 0.8000000000000004
    average_lateral_velocity_mps: -0.2999999999999993
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 6.661338147750939e-16
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_30_h_p0_05
step_cost:
  total: 4494.532297588308
  torque: 4314.17238732694
  posture: 180.35991026136767
problem_key: 7db5e9e395cf7b6e
