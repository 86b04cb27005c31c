problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.1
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
iterations: 11
solve_time_s: 8.554268320003757
dynamics_time_s: 2.2843278200016357
cost:
  total: 4736.607611846847
  torque: 4595.198864271853
  posture: 141.40874757499387
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1826386469026016e-06
    stance_foot_height_m: 1.753015055477869e-06
    rod_closure_m: 2.7942903546573916e-10
    friction_cone_N: 2.902153883062335e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1614688191795228e-05
    average_torso_yaw_rad: 5.142924813772952e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8209480797655672e-11
    touchdown_foot_height_m: 3.646374868715441e-12
    impact_velocity_xy_mps: 7.739715118804114e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.950750754848741e-12
  worst_violation: 1.1614688191795228e-05
  forward_simulation:
    pelvis_deviation_m: 1.4287520377413818e-05
    swing_foot_deviation_m: 9.173200905048476e-05
    forward_sim_deviation_m: 9.173200905048476e-05
    integrator_steps: 101
  forward_sim_deviation_m: 9.173200905048476e-05
  periodicity_residual: 1.8291163250694353e-08
  dynamics_residual_N: 0.5560149363274949
  pair:
    periodicity_a_to_b: 1.8291163250694353e-08
    periodicity_b_to_a: 1.7537991947591536e-08
    average_sagittal_velocity_mps: 0.5999999999999998
    average_lateral_velocity_mps: -0.0999999999999956
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 4.399258735077183e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_p0_10_h_p0_10
step_cost:
  total: 4729.751956362082
  torque: 4585.600880274504
  posture: 144.15107608757842
problem_key: 300953c4df6fe878
