problem:
  speed_mps: -0.6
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
iterations: 14
solve_time_s: 10.2856677499949
dynamics_time_s: 3.1199149189851596
cost:
  total: 3854.4494003968543
  torque: 3693.9148230274513
  posture: 160.53457736940308
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.557701512403976e-06
    stance_foot_height_m: 7.095382115324123e-07
    rod_closure_m: 1.9914114801622418e-10
    friction_cone_N: 1.8422873915894153e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.006595667656923e-05
    average_torso_yaw_rad: 3.6978888001389446e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.041445181440115e-11
    touchdown_foot_height_m: 2.4799468034686356e-12
    impact_velocity_xy_mps: 4.1450454180136376e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.479883462086946e-13
  worst_violation: 1.006595667656923e-05
  forward_simulation:
    pelvis_deviation_m: 1.0937513088684989e-05
    swing_foot_deviation_m: 0.00014576294047030644
    forward_sim_deviation_m: 0.00014576294047030644
    integrator_steps: 101
  forward_sim_deviation_m: 0.00014576294047030644
  periodicity_residual: 2.6032270133979907e-07
  dynamics_residual_N: 0.3567029376490467
  pair:
    periodicity_a_to_b: 2.6032270133979907e-07
    periodicity_b_to_a: 2.6356604510002768e-08
    average_sagittal_velocity_mps: -0.5999999999999989
    average_lateral_velocity_mps: 0.29999999999999916
    average_sagittal_velocity_error_mps: 1.1102230246251565e-15
    average_lateral_velocity_error_mps: 8.326672684688674e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_30
step_cost:
  total: 3921.212481428249
  torque: 3756.640956584838
  posture: 164.5715248434108
problem_key: d48b825cb5b9d4dc
