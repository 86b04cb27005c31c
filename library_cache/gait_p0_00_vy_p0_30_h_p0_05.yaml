problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.3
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
iterations: 7
solve_time_s: 4.515253969999321
dynamics_time_s: 1.1778682220174232
cost:
  total: 4432.966567821761
  torque: 4318.345348845983
  posture: 114.62121897577732
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.099660164401774e-06
    stance_foot_height_m: 9.576821608722752e-07
    rod_closure_m: 2.0300994219013546e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.101739545634219e-05
    average_torso_yaw_rad: 3.380483258217607e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.53506398372216e-11
    touchdown_foot_height_m: 4.291983435322777e-12
    impact_velocity_xy_mps: 3.225489320080044e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.747758156208874e-14
  worst_violation: 1.101739545634219e-05
  forward_simulation:
    pelvis_deviation_m: 1.4782568529993198e-05
    swing_foot_deviation_m: 0.00013735564758376493
    forward_sim_deviation_m: 0.00013735564758376493
    integrator_steps: 101
  forward_sim_deviation_m: 0.00013735564758376493
  periodicity_residual: 1.6689248982793004e-08
  dynamics_residual_N: 0.19979117331716267
  pair:
    periodicity_a_to_b: 1.4854529828411955e-08
    periodicity_b_to_a: 1.6689248982793004e-08
    average_sagittal_velocity_mps: 1.5612511283791264e-16
    average_lateral_velocity_mps: 0.30000000000000004
    average_sagittal_velocity_error_mps: 1.5612511283791264e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_30_h_p0_05
step_cost:
  total: 4613.598566035548
  torque: 4497.796525723038
  posture: 115.80204031250983
problem_key: a210fd997e9548a7
