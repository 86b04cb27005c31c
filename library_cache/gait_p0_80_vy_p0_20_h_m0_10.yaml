problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.2
  step_height_m: -0.1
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
iterations: 14
solve_time_s: 4.47176238099928
dynamics_time_s: 1.0343982650520047
cost:
  total: 4635.764757398472
  torque: 4479.227800105782
  posture: 156.53695729269018
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.477017376877443e-07
    stance_foot_height_m: 1.30887852313466e-07
    rod_closure_m: 1.0970080399630433e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.0857513199462717e-07
    average_torso_yaw_rad: 3.9816489213876684e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.987134165113983e-12
    touchdown_foot_height_m: 1.0468570454946757e-12
    impact_velocity_xy_mps: 1.3834261427397854e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.7977620220553945e-14
  worst_violation: 3.9816489213876684e-07
  forward_simulation:
    pelvis_deviation_m: 4.2551656552161284e-07
    swing_foot_deviation_m: 5.151239116395542e-06
    forward_sim_deviation_m: 5.151239116395542e-06
    integrator_steps: 108
  forward_sim_deviation_m: 5.151239116395542e-06
  periodicity_residual: 4.6117296648162664e-09
  dynamics_residual_N: 0.09500743030475789
  pair:
    periodicity_a_to_b: 4.598697200819402e-09
    periodicity_b_to_a: 4.6117296648162664e-09
    average_sagittal_velocity_mps: 0.8000000000000003
    average_lateral_velocity_mps: 0.19999999999999996
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_20_h_m0_10
step_cost:
  total: 4577.537871222404
  torque: 4426.173629978952
  posture: 151.36424124345172
problem_key: e95f2607a02cf0bc
