problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.2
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
iterations: 7
solve_time_s: 5.302360925001267
dynamics_time_s: 1.3912911230218015
cost:
  total: 4718.190540699911
  torque: 4632.051700450529
  posture: 86.1388402493826
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.779878503875177e-06
    stance_foot_height_m: 1.3515967518043515e-06
    rod_closure_m: 2.8349511627112634e-10
    friction_cone_N: 2.0980261899707134e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3657414207456521e-05
    average_torso_yaw_rad: 3.793409515532361e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0547004608615417e-10
    touchdown_foot_height_m: 9.880915530224854e-12
    impact_velocity_xy_mps: 1.8180124072841863e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.176925223944636e-11
  worst_violation: 1.3657414207456521e-05
  forward_simulation:
    pelvis_deviation_m: 1.704154477372253e-05
    swing_foot_deviation_m: 0.00012533785343510584
    forward_sim_deviation_m: 0.00012533785343510584
    integrator_steps: 102
  forward_sim_deviation_m: 0.00012533785343510584
  periodicity_residual: 1.6753711973294116e-08
  dynamics_residual_N: 0.27799884977492084
  pair:
    periodicity_a_to_b: 1.529440774028501e-08
    periodicity_b_to_a: 1.6753711973294116e-08
    average_sagittal_velocity_mps: 0.20000000000000312
    average_lateral_velocity_mps: 0.1999999999999998
    average_sagittal_velocity_error_mps: 3.1086244689504383e-15
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_20_h_p0_10
step_cost:
  total: 4807.469408735395
  torque: 4720.358560299507
  posture: 87.11084843588782
problem_key: 1b0e79bbda930bb8
