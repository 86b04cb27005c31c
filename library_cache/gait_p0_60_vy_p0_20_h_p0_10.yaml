problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.2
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
iterations: 10
solve_time_s: 7.8994212269972195
dynamics_time_s: 1.987896788996295
cost:
  total: 4773.962261548675
  torque: 4624.439407823752
  posture: 149.52285372492335
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.087282814992487e-06
    stance_foot_height_m: 1.6329199653900006e-06
    rod_closure_m: 2.952282862622724e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2068148434561773e-05
    average_torso_yaw_rad: 4.983857934269705e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2426260710720848e-11
    touchdown_foot_height_m: 1.0945411244023262e-12
    impact_velocity_xy_mps: 4.475957148322718e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.020605904817785e-14
  worst_violation: 1.2068148434561773e-05
  forward_simulation:
    pelvis_deviation_m: 1.226483908658918e-05
    swing_foot_deviation_m: 5.041181406684032e-05
    forward_sim_deviation_m: 5.041181406684032e-05
    integrator_steps: 101
  forward_sim_deviation_m: 5.041181406684032e-05
  periodicity_residual: 1.95344900255634e-08
  dynamics_residual_N: 0.38452521507673154
  pair:
    periodicity_a_to_b: 1.7202799185156437e-08
    periodicity_b_to_a: 1.95344900255634e-08
    average_sagittal_velocity_mps: 0.6000000000000003
    average_lateral_velocity_mps: 0.19999999999999984
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_20_h_p0_10
step_cost:
  total: 4800.858565796792
  torque: 4654.6992095280075
  posture: 146.15935626878493
problem_key: cd376604aed4be15
