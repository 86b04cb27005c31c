problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.2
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
solve_time_s: 5.543274989002384
dynamics_time_s: 1.3150385680055479
cost:
  total: 4635.764757433086
  torque: 4479.227800106177
  posture: 156.53695732690932
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5664348299027075e-07
    stance_foot_height_m: 1.0838949436597911e-07
    rod_closure_m: 9.497747033293535e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3032138686562642e-07
    average_torso_yaw_rad: 3.994601099346299e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.006510937716812e-12
    touchdown_foot_height_m: 6.722677969861479e-13
    impact_velocity_xy_mps: 1.2617275280124574e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.020605904817785e-14
  worst_violation: 3.994601099346299e-07
  forward_simulation:
    pelvis_deviation_m: 3.49792362895259e-07
    swing_foot_deviation_m: 2.3249720316806207e-06
    forward_sim_deviation_m: 2.3249720316806207e-06
    integrator_steps: 106
  forward_sim_deviation_m: 2.3249720316806207e-06
  periodicity_residual: 4.6116048757482986e-09
  dynamics_residual_N: 0.12727171968224837
  pair:
    periodicity_a_to_b: 4.6116048757482986e-09
    periodicity_b_to_a: 4.598575076286693e-09
    average_sagittal_velocity_mps: 0.8000000000000003
    average_lateral_velocity_mps: -0.19999999999999993
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_20_h_m0_10
step_cost:
  total: 4693.991643545718
  torque: 4532.281970177296
  posture: 161.70967336842193
problem_key: 4beb4fc58a31ba35
