problem:
  speed_mps: -0.6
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
iterations: 17
solve_time_s: 7.256112598995969
dynamics_time_s: 1.836154423028347
cost:
  total: 4295.619189709628
  torque: 4129.70770549028
  posture: 165.91148421934741
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9651639529549847e-07
    stance_foot_height_m: 1.1618759172826731e-07
    rod_closure_m: 1.1605927330293753e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1576545053847691e-07
    average_torso_yaw_rad: 3.8188920247015506e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5329249093700544e-11
    touchdown_foot_height_m: 2.2525731280254035e-12
    impact_velocity_xy_mps: 1.3012878968821084e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.707345624410664e-14
  worst_violation: 3.8188920247015506e-07
  forward_simulation:
    pelvis_deviation_m: 2.450852468722623e-07
    swing_foot_deviation_m: 1.4700786566972269e-05
    forward_sim_deviation_m: 1.4700786566972269e-05
    integrator_steps: 104
  forward_sim_deviation_m: 1.4700786566972269e-05
  periodicity_residual: 4.0294481085112466e-09
  dynamics_residual_N: 0.2964632288834359
  pair:
    periodicity_a_to_b: 4.0294481085112466e-09
    periodicity_b_to_a: 3.775320167598295e-09
    average_sagittal_velocity_mps: -0.5999999999999998
    average_lateral_velocity_mps: -0.2999999999999998
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_30_h_p0_05
step_cost:
  total: 4219.044111561738
  torque: 4060.0213087482625
  posture: 159.02280281347552
problem_key: 2721fbe64c1119b9
