problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.3
  step_height_m: -0.05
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
solve_time_s: 5.142438884999137
dynamics_time_s: 1.502773347994662
cost:
  total: 4250.898638467022
  torque: 4141.767925624216
  posture: 109.13071284280534
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.589402303826427e-06
    stance_foot_height_m: 9.428227385963051e-07
    rod_closure_m: 1.2406087268601595e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.023391694231635e-06
    average_torso_yaw_rad: 3.1899411042930325e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2347225013954765e-10
    touchdown_foot_height_m: 1.2159911966236336e-11
    impact_velocity_xy_mps: 3.0120239635778034e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.44626541245907e-12
  worst_violation: 9.023391694231635e-06
  forward_simulation:
    pelvis_deviation_m: 1.0688361703213928e-05
    swing_foot_deviation_m: 0.00011515111706127896
    forward_sim_deviation_m: 0.00011515111706127896
    integrator_steps: 101
  forward_sim_deviation_m: 0.00011515111706127896
  periodicity_residual: 1.6783798920116944e-08
  dynamics_residual_N: 0.10447277012167788
  pair:
    periodicity_a_to_b: 1.6783798920116944e-08
    periodicity_b_to_a: 1.4860869632093987e-08
    average_sagittal_velocity_mps: -0.20000000000000118
    average_lateral_velocity_mps: -0.3000000000000001
    average_sagittal_velocity_error_mps: 1.1657341758564144e-15
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_p0_30_h_m0_05
step_cost:
  total: 4407.741308061189
  torque: 4295.049609622765
  posture: 112.69169843842374
problem_key: 49bffe26797b6051
