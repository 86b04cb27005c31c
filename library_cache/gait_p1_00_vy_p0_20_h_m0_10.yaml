problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.2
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
iterations: 11
solve_time_s: 3.130106338998303
dynamics_time_s: 0.8810609449865296
cost:
  total: 4812.327737948174
  torque: 4656.433625079842
  posture: 155.89411286833106
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.046144486734681e-06
    stance_foot_height_m: 1.8520169626085048e-06
    rod_closure_m: 1.8253520916999832e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0627005260344305e-05
    average_torso_yaw_rad: 5.204501549681533e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.728871055404639e-11
    touchdown_foot_height_m: 1.874833621684502e-12
    impact_velocity_xy_mps: 2.8837002230552855e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.415490526658687e-14
  worst_violation: 1.0627005260344305e-05
  forward_simulation:
    pelvis_deviation_m: 5.222044640438286e-06
    swing_foot_deviation_m: 1.5294616576574515e-05
    forward_sim_deviation_m: 1.5294616576574515e-05
    integrator_steps: 102
  forward_sim_deviation_m: 1.5294616576574515e-05
  periodicity_residual: 3.3501615703812604e-08
  dynamics_residual_N: 0.6134839352857888
  pair:
    periodicity_a_to_b: 2.3093856160727455e-08
    periodicity_b_to_a: 3.3501615703812604e-08
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: 0.20000000000000007
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_20_h_m0_10
step_cost:
  total: 4751.3121114762125
  torque: 4601.322516627579
  posture: 149.98959484863326
problem_key: 29f3ff9fa65cc122
