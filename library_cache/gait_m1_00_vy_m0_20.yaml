problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.2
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
iterations: 39
solve_time_s: 17.188220442003512
dynamics_time_s: 4.642193023013533
cost:
  total: 4074.283729345195
  torque: 3926.128446865596
  posture: 148.15528247959892
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.15334168740533e-06
    stance_foot_height_m: 1.2777564965330002e-06
    rod_closure_m: 1.6998147334135183e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0475651870593766e-05
    average_torso_yaw_rad: 2.4849016245272887e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.8483453881924426e-13
    touchdown_foot_height_m: 7.788075739867395e-13
    impact_velocity_xy_mps: 1.9317880628477724e-14
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.327471962526033e-15
  worst_violation: 1.0475651870593766e-05
  forward_simulation:
    pelvis_deviation_m: 1.3140593018650168e-05
    swing_foot_deviation_m: 0.00016358821333523906
    forward_sim_deviation_m: 0.00016358821333523906
    integrator_steps: 104
  forward_sim_deviation_m: 0.00016358821333523906
  periodicity_residual: 1.6578290124302786e-06
  dynamics_residual_N: 0.4411838496885103
  pair:
    periodicity_a_to_b: 2.7212870568060765e-08
    periodicity_b_to_a: 1.6578290124302786e-06
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: -0.20000000000000007
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_20
step_cost:
  total: 4049.8158808064295
  torque: 3904.62804848769
  posture: 145.18783231873942
problem_key: 5022dc9c03151c96
