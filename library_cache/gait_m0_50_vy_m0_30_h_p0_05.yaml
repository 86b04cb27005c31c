problem:
  speed_mps: -0.5
  lateral_speed_mps: -0.3
  step_height_m: 0.05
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
iterations: 22
solve_time_s: 5.316130693994637
dynamics_time_s: 1.3882085210134392
cost:
  total: 4262.366996431476
  torque: 4107.291682976985
  posture: 155.07531345449087
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.616908236745651e-07
    stance_foot_height_m: 1.1386214002900852e-07
    rod_closure_m: 1.235516133846204e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.885808267193863e-07
    average_torso_yaw_rad: 2.716419456743908e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.4878748183148813e-11
    touchdown_foot_height_m: 3.803263259882783e-12
    impact_velocity_xy_mps: 1.03492613784395e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.992007221626409e-15
  worst_violation: 2.716419456743908e-07
  forward_simulation:
    pelvis_deviation_m: 1.2053228838595387e-07
    swing_foot_deviation_m: 7.049859865904391e-06
    forward_sim_deviation_m: 7.049859865904391e-06
    integrator_steps: 106
  forward_sim_deviation_m: 7.049859865904391e-06
  periodicity_residual: 4.1185315158287494e-09
  dynamics_residual_N: 0.20434061430598405
  pair:
    periodicity_a_to_b: 4.1185315158287494e-09
    periodicity_b_to_a: 3.878304122295617e-09
    average_sagittal_velocity_mps: -0.4999999999999985
    average_lateral_velocity_mps: -0.30000000000000027
    average_sagittal_velocity_error_mps: 1.4988010832439613e-15
    average_lateral_velocity_error_mps: 2.7755575615628914e-16
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_p0_30_h_p0_05
step_cost:
  total: 4188.646149691926
  torque: 4040.790088366779
  posture: 147.85606132514758
problem_key: d6ea9216aa4ea462
