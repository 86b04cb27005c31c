problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.2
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
iterations: 12
solve_time_s: 8.694606311997632
dynamics_time_s: 2.3874085810239194
cost:
  total: 4340.16556661932
  torque: 4188.300667187907
  posture: 151.86489943141453
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.7555024527115e-06
    stance_foot_height_m: 8.926060322406171e-07
    rod_closure_m: 1.3615886196305382e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.80574890517898e-06
    average_torso_yaw_rad: 5.092894341234694e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.702090581770733e-10
    touchdown_foot_height_m: 1.750916078790965e-11
    impact_velocity_xy_mps: 1.834067619999047e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.0761170560490427e-13
  worst_violation: 9.80574890517898e-06
  forward_simulation:
    pelvis_deviation_m: 5.260951124128292e-06
    swing_foot_deviation_m: 2.149452334519426e-05
    forward_sim_deviation_m: 2.149452334519426e-05
    integrator_steps: 100
  forward_sim_deviation_m: 2.149452334519426e-05
  periodicity_residual: 3.1281473189537223e-08
  dynamics_residual_N: 0.49657068883075084
  pair:
    periodicity_a_to_b: 2.2545022293485317e-08
    periodicity_b_to_a: 3.1281473189537223e-08
    average_sagittal_velocity_mps: 0.8000000000000003
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_20_h_m0_05
step_cost:
  total: 4280.209796451306
  torque: 4133.495609196648
  posture: 146.71418725465833
problem_key: b8adec9f6303e9f1
