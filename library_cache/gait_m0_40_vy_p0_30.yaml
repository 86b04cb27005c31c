problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.3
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
iterations: 12
solve_time_s: 10.214797706001264
dynamics_time_s: 2.8020209419555613
cost:
  total: 3864.7671301661926
  torque: 3765.8688735120677
  posture: 98.89825665412528
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1383078416814527e-06
    stance_foot_height_m: 3.84155082681914e-07
    rod_closure_m: 1.4901402334288605e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.989821663004332e-06
    average_torso_yaw_rad: 2.3666172725608217e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.4159972197628695e-11
    touchdown_foot_height_m: 4.199599001886156e-12
    impact_velocity_xy_mps: 3.349195920598902e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.623767952376511e-13
  worst_violation: 8.989821663004332e-06
  forward_simulation:
    pelvis_deviation_m: 1.0088282434725205e-05
    swing_foot_deviation_m: 0.00010329307246085049
    forward_sim_deviation_m: 0.00010329307246085049
    integrator_steps: 101
  forward_sim_deviation_m: 0.00010329307246085049
  periodicity_residual: 3.9512345784142866e-08
  dynamics_residual_N: 0.17872743918331935
  pair:
    periodicity_a_to_b: 2.3065971022084852e-08
    periodicity_b_to_a: 3.9512345784142866e-08
    average_sagittal_velocity_mps: -0.39999999999999963
    average_lateral_velocity_mps: 0.2999999999999993
    average_sagittal_velocity_error_mps: 3.885780586188048e-16
    average_lateral_velocity_error_mps: 6.661338147750939e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_30
step_cost:
  total: 3901.125498379188
  torque: 3801.9860398989467
  posture: 99.13945848024112
problem_key: 8a7b987bb2b58658
