problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.2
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
iterations: 9
solve_time_s: 2.5022377139976015
dynamics_time_s: 0.686238456000865
cost:
  total: 4717.622816512666
  torque: 4632.23805837795
  posture: 85.38475813471563
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 5.255308790280688e-06
    stance_foot_height_m: 1.5940693725152721e-06
    rod_closure_m: 2.491993278397331e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1880848213524229e-05
    average_torso_yaw_rad: 3.7534868983887977e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.3524774405135356e-11
    touchdown_foot_height_m: 4.387878949074775e-12
    impact_velocity_xy_mps: 4.560548987064816e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.906386491005833e-14
  worst_violation: 1.1880848213524229e-05
  forward_simulation:
    pelvis_deviation_m: 2.0843054104159355e-05
    swing_foot_deviation_m: 0.00016272948445610167
    forward_sim_deviation_m: 0.00016272948445610167
    integrator_steps: 101
  forward_sim_deviation_m: 0.00016272948445610167
  periodicity_residual: 1.759625711805768e-08
  dynamics_residual_N: 0.20871217717448065
  pair:
    periodicity_a_to_b: 1.759625711805768e-08
    periodicity_b_to_a: 1.6563531213265037e-08
    average_sagittal_velocity_mps: 1.0408340855860843e-16
    average_lateral_velocity_mps: -0.2000000000000001
    average_sagittal_velocity_error_mps: 1.0408340855860843e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_20_h_p0_10
step_cost:
  total: 4621.088604820218
  torque: 4536.405965547499
  posture: 84.68263927271899
problem_key: fac1c972e5286387
