problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.3
  step_height_m: -0.1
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
iterations: 14
solve_time_s: 7.395999578999181
dynamics_time_s: 2.2747378789645154
cost:
  total: 4594.29029645002
  torque: 4478.98725695193
  posture: 115.30303949808983
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.447163860317848e-06
    stance_foot_height_m: 1.314590108394964e-06
    rod_closure_m: 1.0857492682703196e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.537190295311796e-06
    average_torso_yaw_rad: 2.4566958044936306e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.423406490610489e-10
    touchdown_foot_height_m: 2.3489585276870173e-11
    impact_velocity_xy_mps: 4.10315852475418e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0178524689763435e-12
  worst_violation: 9.537190295311796e-06
  forward_simulation:
    pelvis_deviation_m: 8.366004927607136e-06
    swing_foot_deviation_m: 0.00011776929425483723
    forward_sim_deviation_m: 0.00011776929425483723
    integrator_steps: 101
  forward_sim_deviation_m: 0.00011776929425483723
  periodicity_residual: 1.973846819325331e-08
  dynamics_residual_N: 0.22923095851271036
  pair:
    periodicity_a_to_b: 1.973846819325331e-08
    periodicity_b_to_a: 1.4393136626988934e-08
    average_sagittal_velocity_mps: 0.2000000000000005
    average_lateral_velocity_mps: -0.3000000000000001
    average_sagittal_velocity_error_mps: 4.996003610813204e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_30_h_m0_10
step_cost:
  total: 4749.56209031153
  torque: 4632.16002212941
  posture: 117.40206818211905
problem_key: 5bc73568797dc24e
