problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.1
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
iterations: 9
solve_time_s: 2.1726948499999708
dynamics_time_s: 0.5504642810192308
cost:
  total: 4186.90740635148
  torque: 4117.255113477038
  posture: 69.65229287444112
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.7960523208702135e-06
    stance_foot_height_m: 1.2536248995553834e-06
    rod_closure_m: 1.7572110433405896e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.117172662017448e-06
    average_torso_yaw_rad: 3.0384701613133313e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.1811211505683813e-12
    touchdown_foot_height_m: 7.210690378123275e-13
    impact_velocity_xy_mps: 1.7332723797891525e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.4424906541753444e-15
  worst_violation: 9.117172662017448e-06
  forward_simulation:
    pelvis_deviation_m: 1.4774699270910605e-05
    swing_foot_deviation_m: 0.00010658815860003221
    forward_sim_deviation_m: 0.00010658815860003221
    integrator_steps: 100
  forward_sim_deviation_m: 0.00010658815860003221
  periodicity_residual: 1.7000175267511963e-08
  dynamics_residual_N: 0.20130433671935588
  pair:
    periodicity_a_to_b: 1.7000175267511963e-08
    periodicity_b_to_a: 1.528374427017809e-08
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: -0.10000000000000002
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_p0_10_h_p0_05
step_cost:
  total: 4149.030744480751
  torque: 4079.6522952114315
  posture: 69.3784492693203
problem_key: 8aaa4786bdaa53fb
