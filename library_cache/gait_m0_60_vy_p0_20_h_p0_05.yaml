problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.2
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
iterations: 15
solve_time_s: 6.241136409000319
dynamics_time_s: 1.591528959965217
cost:
  total: 4242.555700129624
  torque: 4097.085987800868
  posture: 145.4697123287567
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.463139908397526e-07
    stance_foot_height_m: 9.33705550446029e-08
    rod_closure_m: 7.501299581491594e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.110869634261768e-07
    average_torso_yaw_rad: 4.3228001512444873e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5694151646171353e-12
    touchdown_foot_height_m: 2.845154667419081e-13
    impact_velocity_xy_mps: 1.1040860066480196e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-16
  worst_violation: 4.3228001512444873e-07
  forward_simulation:
    pelvis_deviation_m: 9.33495667389898e-08
    swing_foot_deviation_m: 2.807316235498894e-06
    forward_sim_deviation_m: 2.807316235498894e-06
    integrator_steps: 110
  forward_sim_deviation_m: 2.807316235498894e-06
  periodicity_residual: 3.968257833442124e-09
  dynamics_residual_N: 0.09421772419435115
  pair:
    periodicity_a_to_b: 3.787723579229407e-09
    periodicity_b_to_a: 3.968257833442124e-09
    average_sagittal_velocity_mps: -0.5999999999999999
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_20_h_p0_05
step_cost:
  total: 4296.327470990558
  torque: 4146.236624768484
  posture: 150.09084622207408
problem_key: 7c83c107b121d74a
