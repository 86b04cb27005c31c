problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.3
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
iterations: 18
solve_time_s: 13.720150768000167
dynamics_time_s: 4.521342231040762
cost:
  total: 4539.402296053737
  torque: 4427.658775423626
  posture: 111.7435206301096
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.204285118089568e-06
    stance_foot_height_m: 1.2719359639076777e-06
    rod_closure_m: 1.1308431968615196e-10
    friction_cone_N: 3.733079652401842e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0265250675347681e-05
    average_torso_yaw_rad: 2.5703080266085846e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.1462969778898336e-11
    touchdown_foot_height_m: 2.5658919433624305e-12
    impact_velocity_xy_mps: 1.888680531414444e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.106404022901188e-13
  worst_violation: 1.0265250675347681e-05
  forward_simulation:
    pelvis_deviation_m: 8.739140353330045e-06
    swing_foot_deviation_m: 8.58531137683216e-05
    forward_sim_deviation_m: 8.58531137683216e-05
    integrator_steps: 101
  forward_sim_deviation_m: 8.58531137683216e-05
  periodicity_residual: 3.093242606500013e-08
  dynamics_residual_N: 0.32419667267916985
  pair:
    periodicity_a_to_b: 3.093242606500013e-08
    periodicity_b_to_a: 1.5898653171753097e-08
    average_sagittal_velocity_mps: 0.400000000000001
    average_lateral_velocity_mps: -0.3000000000000004
    average_sagittal_velocity_error_mps: 9.992007221626409e-16
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_30_h_m0_10
step_cost:
  total: 4664.535925553886
  torque: 4548.7933023830965
  posture: 115.74262317078954
problem_key: 30a8702ea0e0bcfc
