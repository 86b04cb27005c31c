problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.1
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
iterations: 13
solve_time_s: 5.084197506002965
dynamics_time_s: 1.3024491890173522
cost:
  total: 4477.107144952851
  torque: 4341.705589867319
  posture: 135.40155508553147
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9754444820913042e-07
    stance_foot_height_m: 1.975476051768732e-07
    rod_closure_m: 8.293499220712874e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.365767721512757e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.556128896382871e-07
    average_torso_yaw_rad: 2.398082897970416e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.4004335609614545e-11
    touchdown_foot_height_m: 4.0388456468143374e-12
    impact_velocity_xy_mps: 1.7382525974163343e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.392486788328824e-14
  worst_violation: 2.365767721512757e-05
  forward_simulation:
    pelvis_deviation_m: 2.0509845960818196e-07
    swing_foot_deviation_m: 2.275678474233742e-06
    forward_sim_deviation_m: 2.275678474233742e-06
    integrator_steps: 103
  forward_sim_deviation_m: 2.275678474233742e-06
  periodicity_residual: 4.087664873253516e-09
  dynamics_residual_N: 0.09454011246881677
  pair:
    periodicity_a_to_b: 3.964521599897353e-09
    periodicity_b_to_a: 4.087664873253516e-09
    average_sagittal_velocity_mps: -0.9999999999999998
    average_lateral_velocity_mps: 0.1000000000000004
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_m0_10_h_p0_05
step_cost:
  total: 4506.818946602159
  torque: 4368.993617842587
  posture: 137.82532875957156
problem_key: 92ea92cd7e755236
