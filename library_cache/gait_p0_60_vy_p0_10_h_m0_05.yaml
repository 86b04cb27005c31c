problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.1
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
iterations: 11
solve_time_s: 10.82083261400112
dynamics_time_s: 3.2232081510373973
cost:
  total: 4174.594988294829
  torque: 4038.8166364178423
  posture: 135.77835187698622
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1221717316777244e-06
    stance_foot_height_m: 7.406408401230968e-07
    rod_closure_m: 1.1660294951809647e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.693859758825985e-06
    average_torso_yaw_rad: 4.562317290732372e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3102714930047173e-11
    touchdown_foot_height_m: 2.295920398243112e-12
    impact_velocity_xy_mps: 6.837451438368447e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.462919171530302e-13
  worst_violation: 9.693859758825985e-06
  forward_simulation:
    pelvis_deviation_m: 5.323499930223985e-06
    swing_foot_deviation_m: 2.4416439523671034e-05
    forward_sim_deviation_m: 2.4416439523671034e-05
    integrator_steps: 101
  forward_sim_deviation_m: 2.4416439523671034e-05
  periodicity_residual: 2.454897907178122e-08
  dynamics_residual_N: 0.37110382513240125
  pair:
    periodicity_a_to_b: 2.150833311453937e-08
    periodicity_b_to_a: 2.454897907178122e-08
    average_sagittal_velocity_mps: 0.6000000000000013
    average_lateral_velocity_mps: 0.09999999999999998
    average_sagittal_velocity_error_mps: 1.3322676295501878e-15
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_m0_10_h_m0_05
step_cost:
  total: 4144.095486651566
  torque: 4010.9596784853034
  posture: 133.13580816626214
problem_key: f63990f94df33d74
