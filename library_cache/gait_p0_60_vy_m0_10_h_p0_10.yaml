problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.1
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
iterations: 13
solve_time_s: 3.0527801569987787
dynamics_time_s: 0.7113913289867924
cost:
  total: 4721.872516308165
  torque: 4577.385495495451
  posture: 144.48702081271378
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0374861503237298e-07
    stance_foot_height_m: 1.037483430763042e-07
    rod_closure_m: 1.0973233433020368e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5260361928910661e-07
    average_torso_yaw_rad: 4.559557997114126e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0419535378554746e-12
    touchdown_foot_height_m: 4.1840142461779806e-13
    impact_velocity_xy_mps: 8.365358752926433e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7541523789077473e-14
  worst_violation: 4.559557997114126e-07
  forward_simulation:
    pelvis_deviation_m: 2.9442448796353183e-07
    swing_foot_deviation_m: 5.123349584646346e-06
    forward_sim_deviation_m: 5.123349584646346e-06
    integrator_steps: 109
  forward_sim_deviation_m: 5.123349584646346e-06
  periodicity_residual: 3.756182032077504e-09
  dynamics_residual_N: 0.0976461839425724
  pair:
    periodicity_a_to_b: 3.5729681435725524e-09
    periodicity_b_to_a: 3.756182032077504e-09
    average_sagittal_velocity_mps: 0.6
    average_lateral_velocity_mps: -0.10000000000000016
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.5265566588595902e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_p0_10_h_p0_10
step_cost:
  total: 4713.656356597251
  torque: 4566.8496862089105
  posture: 146.80667038834088
problem_key: a151fa26dde1dc49
