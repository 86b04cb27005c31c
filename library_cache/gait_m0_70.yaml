problem:
  speed_mps: -0.7
  lateral_speed_mps: 0.0
  step_height_m: 0.0
  step_time_s: 0.4
  num_knots: 18
  refined_end_intervals: 2
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
  lift_off_pitch_rate: true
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
    warm_start_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 23
solve_time_s: 4.648699691002548
dynamics_time_s: 1.3987941800005501
cost:
  total: 3811.1307727255194
  torque: 3680.411567166072
  posture: 130.7192055594473
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6536399651129186e-06
    stance_foot_height_m: 6.920477488639443e-07
    rod_closure_m: 1.617239675510973e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.2462264272243848e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.613467902993002e-06
    average_torso_yaw_rad: 5.30888023572533e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.545525514036153e-12
    touchdown_foot_height_m: 6.935285679077197e-13
    impact_velocity_xy_mps: 7.480616820432218e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.220446049250313e-16
    unit_quaternion: 6.128431095930864e-14
  worst_violation: 2.2462264272243848e-05
  forward_simulation:
    pelvis_deviation_m: 1.0113128815846932e-05
    swing_foot_deviation_m: 0.00014218337060046578
    forward_sim_deviation_m: 0.00014218337060046578
    integrator_steps: 222
  forward_sim_deviation_m: 0.00014218337060046578
  periodicity_residual: 2.1763240265482153e-08
  dynamics_residual_N: 0.3835958063629601
initial_guess: warm-primal-dual
problem_key: 4f9b4ee4b9665e18
