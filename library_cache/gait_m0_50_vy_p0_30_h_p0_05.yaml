problem:
  speed_mps: -0.5
  lateral_speed_mps: 0.3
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
iterations: 29
solve_time_s: 6.267288258000917
dynamics_time_s: 1.4301909760106355
cost:
  total: 4262.36699625158
  torque: 4107.291682111513
  posture: 155.0753141400665
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.958861991148481e-08
    stance_foot_height_m: 8.958568253197852e-08
    rod_closure_m: 7.816358671419721e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.252240991958776e-08
    average_torso_yaw_rad: 2.724758918639476e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.23471604633352e-12
    touchdown_foot_height_m: 8.112954752448331e-13
    impact_velocity_xy_mps: 1.5377527593299356e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1102230246251565e-15
  worst_violation: 2.724758918639476e-07
  forward_simulation:
    pelvis_deviation_m: 6.644038332199024e-08
    swing_foot_deviation_m: 2.884574475985437e-06
    forward_sim_deviation_m: 2.884574475985437e-06
    integrator_steps: 112
  forward_sim_deviation_m: 2.884574475985437e-06
  periodicity_residual: 4.1033310083093966e-09
  dynamics_residual_N: 0.07574200890758931
  pair:
    periodicity_a_to_b: 3.86176979283448e-09
    periodicity_b_to_a: 4.1033310083093966e-09
    average_sagittal_velocity_mps: -0.49999999999999856
    average_lateral_velocity_mps: 0.3000000000000002
    average_sagittal_velocity_error_mps: 1.4432899320127035e-15
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_m0_30_h_p0_05
step_cost:
  total: 4336.087845956894
  torque: 4173.793279774254
  posture: 162.29456618264015
problem_key: 3a11e6e55b384a8a
