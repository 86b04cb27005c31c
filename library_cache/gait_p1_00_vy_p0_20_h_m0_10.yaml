problem:
  speed_mps: 1.0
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
iterations: 13
solve_time_s: 3.1100280600003316
dynamics_time_s: 0.7410401229935815
cost:
  total: 4801.770625699248
  torque: 4643.332522979138
  posture: 158.43810272010904
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6807445343824945e-07
    stance_foot_height_m: 1.4125141439835787e-07
    rod_closure_m: 1.343140043630342e-10
    friction_cone_N: 2.3207883527178037e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.0217259859543318e-07
    average_torso_yaw_rad: 4.258453547558924e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4040950526963775e-11
    touchdown_foot_height_m: 1.6454615447969445e-12
    impact_velocity_xy_mps: 1.5485873000598005e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.484501741648273e-14
  worst_violation: 4.258453547558924e-07
  forward_simulation:
    pelvis_deviation_m: 2.597760045639742e-07
    swing_foot_deviation_m: 3.088782550573029e-06
    forward_sim_deviation_m: 3.088782550573029e-06
    integrator_steps: 106
  forward_sim_deviation_m: 3.088782550573029e-06
  periodicity_residual: 4.530803732194499e-09
  dynamics_residual_N: 0.1637888183293672
  pair:
    periodicity_a_to_b: 4.530803732194499e-09
    periodicity_b_to_a: 4.513718288023938e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: 0.19999999999999996
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_20_h_m0_10
step_cost:
  total: 4742.4702065187685
  torque: 4589.293220003458
  posture: 153.17698651530986
problem_key: e6d08065c952000b
