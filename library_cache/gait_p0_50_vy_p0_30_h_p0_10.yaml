problem:
  speed_mps: 0.5
  lateral_speed_mps: 0.3
  step_height_m: 0.1
  step_time_s: 0.4
  num_knots: 11
  refined_end_intervals: 2
  collocation: lobatto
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
    cold_start: auto
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    banded_stage_mu_init: 1.0e-07
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 31
solve_time_s: 7.018571303997305
dynamics_time_s: 1.5943676400202094
cost:
  total: 4769.6313488375545
  torque: 4608.365011223081
  posture: 161.26633761447368
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6443862717319124e-07
    stance_foot_height_m: 1.3816337864069883e-07
    rod_closure_m: 2.599134241165757e-10
    friction_cone_N: 1.30984821008996e-10
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.8957363179820937e-07
    average_torso_yaw_rad: 2.98951017023083e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.574514639950308e-13
    touchdown_foot_height_m: 4.243758122690622e-12
    impact_velocity_xy_mps: 2.7055323259528308e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.766321002440236e-13
  worst_violation: 2.98951017023083e-07
  forward_simulation:
    pelvis_deviation_m: 8.125397197241879e-07
    swing_foot_deviation_m: 2.585482027957362e-06
    forward_sim_deviation_m: 2.585482027957362e-06
    integrator_steps: 101
  forward_sim_deviation_m: 2.585482027957362e-06
  periodicity_residual: 4.008083198669965e-09
  dynamics_residual_N: 0.17809436201333284
  pair:
    periodicity_a_to_b: 4.008083198669965e-09
    periodicity_b_to_a: 3.4622642530734993e-09
    average_sagittal_velocity_mps: 0.49999999999998557
    average_lateral_velocity_mps: 0.3000000000000033
    average_sagittal_velocity_error_mps: 1.4432899320127035e-14
    average_lateral_velocity_error_mps: 3.3306690738754696e-15
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_m0_30_h_p0_10
step_cost:
  total: 4838.181032418463
  torque: 4679.758925708839
  posture: 158.42210670962308
problem_key: 16873805d051c463
