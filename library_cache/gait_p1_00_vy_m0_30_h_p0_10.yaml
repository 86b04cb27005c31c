problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.3
  step_height_m: 0.1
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
iterations: 15
solve_time_s: 8.56436930700147
dynamics_time_s: 3.030812470053206
cost:
  total: 5143.781234384153
  torque: 4952.937923771002
  posture: 190.8433106131516
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.8357153648017608e-06
    stance_foot_height_m: 2.5917153883489585e-06
    rod_closure_m: 3.204752019314583e-10
    friction_cone_N: 6.35602891881995e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2523854735292994e-05
    average_torso_yaw_rad: 6.526713934888392e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.864739568814376e-10
    touchdown_foot_height_m: 1.931510507091616e-11
    impact_velocity_xy_mps: 3.8885062704496764e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.155076448521868e-13
  worst_violation: 1.2523854735292994e-05
  forward_simulation:
    pelvis_deviation_m: 1.4264212225974813e-05
    swing_foot_deviation_m: 9.480358985324541e-05
    forward_sim_deviation_m: 9.480358985324541e-05
    integrator_steps: 103
  forward_sim_deviation_m: 9.480358985324541e-05
  periodicity_residual: 2.3300918083890565e-08
  dynamics_residual_N: 0.7229134304919818
  pair:
    periodicity_a_to_b: 2.3300918083890565e-08
    periodicity_b_to_a: 1.818111527995825e-08
    average_sagittal_velocity_mps: 1.0000000000000007
    average_lateral_velocity_mps: -0.29999999999999993
    average_sagittal_velocity_error_mps: 6.661338147750939e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_30_h_p0_10
step_cost:
  total: 5101.314916066449
  torque: 4905.988361599282
  posture: 195.32655446716655
problem_key: 140a853067e378ca
