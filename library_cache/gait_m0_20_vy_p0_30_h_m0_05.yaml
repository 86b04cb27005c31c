problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.3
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
iterations: 9
solve_time_s: 6.953274532002979
dynamics_time_s: 1.815010426020308
cost:
  total: 4250.898638468334
  torque: 4141.7679256293495
  posture: 109.13071283898381
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.39917758838859e-06
    stance_foot_height_m: 1.042026252798256e-06
    rod_closure_m: 1.0611389544834537e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.938096980140306e-06
    average_torso_yaw_rad: 3.2525933524598055e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.656621472676264e-10
    touchdown_foot_height_m: 2.3249888125853602e-11
    impact_velocity_xy_mps: 3.9246050853591896e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.4449331448295197e-12
  worst_violation: 6.938096980140306e-06
  forward_simulation:
    pelvis_deviation_m: 9.106424520026012e-06
    swing_foot_deviation_m: 9.48817650174027e-05
    forward_sim_deviation_m: 9.48817650174027e-05
    integrator_steps: 98
  forward_sim_deviation_m: 9.48817650174027e-05
  periodicity_residual: 1.6783799183794912e-08
  dynamics_residual_N: 0.16557141059287162
  pair:
    periodicity_a_to_b: 1.486086315116708e-08
    periodicity_b_to_a: 1.6783799183794912e-08
    average_sagittal_velocity_mps: -0.20000000000000118
    average_lateral_velocity_mps: 0.3000000000000001
    average_sagittal_velocity_error_mps: 1.1657341758564144e-15
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_30_h_m0_05
step_cost:
  total: 4094.055968921728
  torque: 3988.486241673253
  posture: 105.5697272484747
problem_key: adef709262a2b068
