problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.3
  step_height_m: 0.0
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
solve_time_s: 6.261005475003913
dynamics_time_s: 1.5096046670441865
cost:
  total: 3997.8272040689853
  torque: 3892.8218315239506
  posture: 105.00537254503492
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 6.28268907176821e-08
    stance_foot_height_m: 3.890046835347549e-08
    rod_closure_m: 2.4188873126718136e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 4.1854746472302896e-08
    average_torso_yaw_rad: 3.0897645276629763e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.5011071110483943e-12
    touchdown_foot_height_m: 5.048531037665782e-13
    impact_velocity_xy_mps: 8.146552443050181e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.884981308350689e-15
  worst_violation: 3.0897645276629763e-07
  forward_simulation:
    pelvis_deviation_m: 1.0266514589269841e-07
    swing_foot_deviation_m: 1.1352522915457668e-06
    forward_sim_deviation_m: 1.1352522915457668e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.1352522915457668e-06
  periodicity_residual: 4.138622000660064e-09
  dynamics_residual_N: 0.020039760722966093
  pair:
    periodicity_a_to_b: 4.138622000660064e-09
    periodicity_b_to_a: 3.90996468535576e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: -0.2999999999999999
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_30
step_cost:
  total: 3995.5469163188463
  torque: 3890.3518359904297
  posture: 105.19508032841647
problem_key: b718be3e8c5bc741
