problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.2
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
iterations: 16
solve_time_s: 4.4189161239992245
dynamics_time_s: 1.0605612660001498
cost:
  total: 3794.35021069698
  torque: 3650.019307640796
  posture: 144.33090305618427
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5792783578105762e-07
    stance_foot_height_m: 8.927981381967598e-08
    rod_closure_m: 7.566614002030292e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1759229836684846e-07
    average_torso_yaw_rad: 4.189665765534645e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.0340779937942758e-12
    touchdown_foot_height_m: 9.492198693727971e-13
    impact_velocity_xy_mps: 8.493823699939895e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0880185641326534e-14
  worst_violation: 4.189665765534645e-07
  forward_simulation:
    pelvis_deviation_m: 1.848825496151334e-07
    swing_foot_deviation_m: 6.092716041153414e-06
    forward_sim_deviation_m: 6.092716041153414e-06
    integrator_steps: 102
  forward_sim_deviation_m: 6.092716041153414e-06
  periodicity_residual: 4.257442454136395e-09
  dynamics_residual_N: 0.18163163949441596
  pair:
    periodicity_a_to_b: 4.257442454136395e-09
    periodicity_b_to_a: 4.023668620511955e-09
    average_sagittal_velocity_mps: -0.5999999999999998
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_20
step_cost:
  total: 3750.9843044628906
  torque: 3609.822267323216
  posture: 141.16203713967468
problem_key: 0e5ea9245fc85302
