problem:
  speed_mps: -0.8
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
iterations: 12
solve_time_s: 5.398743824000121
dynamics_time_s: 1.480854112021916
cost:
  total: 4134.953749923896
  torque: 3995.8053094654297
  posture: 139.1484404584662
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.070883941995838e-06
    stance_foot_height_m: 2.0469122103752846e-06
    rod_closure_m: 1.399536042612226e-10
    friction_cone_N: 6.253204777774791e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1398241438696716e-05
    average_torso_yaw_rad: 4.99624806938985e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.282902474992282e-11
    touchdown_foot_height_m: 3.736497222739388e-12
    impact_velocity_xy_mps: 1.7580260164296035e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0436096431476471e-14
  worst_violation: 1.1398241438696716e-05
  forward_simulation:
    pelvis_deviation_m: 1.1869432305515185e-05
    swing_foot_deviation_m: 0.00015824603812207108
    forward_sim_deviation_m: 0.00015824603812207108
    integrator_steps: 101
  forward_sim_deviation_m: 0.00015824603812207108
  periodicity_residual: 6.472124608469798e-08
  dynamics_residual_N: 0.3956686851303033
  pair:
    periodicity_a_to_b: 6.472124608469798e-08
    periodicity_b_to_a: 2.644402963269954e-08
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.09999999999999995
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_80_vy_m0_10_h_m0_05
step_cost:
  total: 4122.899126171245
  torque: 3983.422854760252
  posture: 139.47627141099372
problem_key: 44218b764be6ba36
