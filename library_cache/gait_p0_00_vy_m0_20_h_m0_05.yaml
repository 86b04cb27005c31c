problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.2
  step_height_m: -0.05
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
solve_time_s: 4.6646276929968735
dynamics_time_s: 1.06103899901791
cost:
  total: 4149.220381587599
  torque: 4067.8177420479233
  posture: 81.40263953967596
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0513089848673829e-07
    stance_foot_height_m: 5.668108900985791e-08
    rod_closure_m: 3.93565180445421e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.145507029685713e-08
    average_torso_yaw_rad: 2.568131128680715e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2339928554281507e-10
    touchdown_foot_height_m: 1.1479907302547332e-11
    impact_velocity_xy_mps: 1.2793511909581223e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.661338147750939e-15
  worst_violation: 2.568131128680715e-07
  forward_simulation:
    pelvis_deviation_m: 1.463640545616557e-07
    swing_foot_deviation_m: 1.1346237793149411e-06
    forward_sim_deviation_m: 1.1346237793149411e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.1346237793149411e-06
  periodicity_residual: 4.264281094901179e-09
  dynamics_residual_N: 0.03258817789718904
  pair:
    periodicity_a_to_b: 4.264281094901179e-09
    periodicity_b_to_a: 4.126295805040314e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_20_h_m0_05
step_cost:
  total: 4240.978814614689
  torque: 4158.148502444719
  posture: 82.83031216997037
problem_key: 425271dca96df7e9
