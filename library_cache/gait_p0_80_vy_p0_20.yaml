problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.2
  step_height_m: 0.0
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
solve_time_s: 8.520583208999597
dynamics_time_s: 2.206422927949461
cost:
  total: 4040.8746074336027
  torque: 3894.131678574479
  posture: 146.7429288591238
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.59274863381731e-06
    stance_foot_height_m: 8.571437019253003e-07
    rod_closure_m: 1.3710410584621968e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.268073664105008e-06
    average_torso_yaw_rad: 5.740989260285406e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8841881746555616e-10
    touchdown_foot_height_m: 2.033847396054611e-11
    impact_velocity_xy_mps: 6.8614003367883925e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.503863865716994e-13
  worst_violation: 9.268073664105008e-06
  forward_simulation:
    pelvis_deviation_m: 7.357241513034856e-06
    swing_foot_deviation_m: 3.016758345792401e-05
    forward_sim_deviation_m: 3.016758345792401e-05
    integrator_steps: 101
  forward_sim_deviation_m: 3.016758345792401e-05
  periodicity_residual: 3.2933330285089824e-08
  dynamics_residual_N: 0.519798400361374
  pair:
    periodicity_a_to_b: 2.1983824094462534e-08
    periodicity_b_to_a: 3.2933330285089824e-08
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: 0.19999999999999937
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 6.38378239159465e-16
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_20
step_cost:
  total: 4060.655460460201
  torque: 3916.8252259813257
  posture: 143.83023447887538
problem_key: da8102de7eb50474
