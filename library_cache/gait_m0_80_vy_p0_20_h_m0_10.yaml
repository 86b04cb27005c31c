problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.2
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
iterations: 13
solve_time_s: 9.470117664997815
dynamics_time_s: 2.65609467500326
cost:
  total: 4432.735635300655
  torque: 4272.613343706711
  posture: 160.1222915939439
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.8362393832206956e-06
    stance_foot_height_m: 2.836239375934857e-06
    rod_closure_m: 1.385701553502372e-10
    friction_cone_N: 3.035271943112947e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1850373910321549e-05
    average_torso_yaw_rad: 4.445396672449718e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.7176266562884544e-11
    touchdown_foot_height_m: 4.2465475580399925e-12
    impact_velocity_xy_mps: 5.099115574225266e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.84297022087776e-14
  worst_violation: 1.1850373910321549e-05
  forward_simulation:
    pelvis_deviation_m: 1.1781360619603828e-05
    swing_foot_deviation_m: 0.0001371029694841918
    forward_sim_deviation_m: 0.0001371029694841918
    integrator_steps: 98
  forward_sim_deviation_m: 0.0001371029694841918
  periodicity_residual: 6.804866028442547e-07
  dynamics_residual_N: 0.316979166500305
  pair:
    periodicity_a_to_b: 6.804866028442547e-07
    periodicity_b_to_a: 2.3480754562932304e-08
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.19999999999999996
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_20_h_m0_10
step_cost:
  total: 4406.83851671778
  torque: 4246.267743793474
  posture: 160.57077292430583
problem_key: 6cfabd4aaa7bba21
