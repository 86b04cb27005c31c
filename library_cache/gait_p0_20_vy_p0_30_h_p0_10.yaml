problem:
  speed_mps: 0.2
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
iterations: 10
solve_time_s: 2.533173498006363
dynamics_time_s: 0.6024896170347347
cost:
  total: 4839.936073921912
  torque: 4723.905755573675
  posture: 116.03031834823665
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.023940694685706e-08
    stance_foot_height_m: 8.469792353582584e-08
    rod_closure_m: 1.1104239749926137e-10
    friction_cone_N: 9.630069015909078e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.290015015509907e-07
    average_torso_yaw_rad: 4.1166972854700043e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.809785459988708e-10
    touchdown_foot_height_m: 2.766135931420166e-11
    impact_velocity_xy_mps: 3.907938469355221e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.113687251423471e-13
  worst_violation: 4.1166972854700043e-07
  forward_simulation:
    pelvis_deviation_m: 1.4898689208378828e-07
    swing_foot_deviation_m: 3.854154922804673e-06
    forward_sim_deviation_m: 3.854154922804673e-06
    integrator_steps: 112
  forward_sim_deviation_m: 3.854154922804673e-06
  periodicity_residual: 4.434224432081635e-09
  dynamics_residual_N: 0.0744735940912733
  pair:
    periodicity_a_to_b: 4.434224432081635e-09
    periodicity_b_to_a: 3.756903010909696e-09
    average_sagittal_velocity_mps: 0.20000000000000018
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 1.6653345369377348e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_30_h_p0_10
step_cost:
  total: 5008.824260965978
  torque: 4890.071236899774
  posture: 118.75302406620442
problem_key: d1960b81db778404
