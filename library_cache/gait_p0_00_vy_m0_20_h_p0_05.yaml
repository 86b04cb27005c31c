problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.2
  step_height_m: 0.05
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
iterations: 9
solve_time_s: 3.4877044999957434
dynamics_time_s: 0.915609688978293
cost:
  total: 4279.8645237625005
  torque: 4198.850492690766
  posture: 81.01403107173363
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.831122311203643e-08
    stance_foot_height_m: 6.310659267372287e-08
    rod_closure_m: 5.4364068802215115e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 4.5617000956681174e-08
    average_torso_yaw_rad: 3.09524957471766e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.2225119604201775e-10
    touchdown_foot_height_m: 2.0815793533301985e-11
    impact_velocity_xy_mps: 1.6455080787541876e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.417888360170764e-14
  worst_violation: 3.09524957471766e-07
  forward_simulation:
    pelvis_deviation_m: 6.47639818836253e-08
    swing_foot_deviation_m: 2.0129995789005955e-06
    forward_sim_deviation_m: 2.0129995789005955e-06
    integrator_steps: 116
  forward_sim_deviation_m: 2.0129995789005955e-06
  periodicity_residual: 3.973211315511094e-09
  dynamics_residual_N: 0.03788452803223663
  pair:
    periodicity_a_to_b: 3.932183911814491e-09
    periodicity_b_to_a: 3.973211315511094e-09
    average_sagittal_velocity_mps: 1.734723475976807e-17
    average_lateral_velocity_mps: -0.20000000000000007
    average_sagittal_velocity_error_mps: 1.734723475976807e-17
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_20_h_p0_05
step_cost:
  total: 4183.994046265704
  torque: 4104.12225299381
  posture: 79.87179327189367
problem_key: 3f25c4e019c0a673
