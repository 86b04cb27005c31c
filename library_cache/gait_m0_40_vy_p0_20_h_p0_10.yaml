problem:
  speed_mps: -0.4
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
iterations: 36
solve_time_s: 30.12170631099434
dynamics_time_s: 10.66517260204273
cost:
  total: 4640.128739087047
  torque: 4537.50557579361
  posture: 102.623163293436
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.116721905878749e-06
    stance_foot_height_m: 1.6963601897970748e-06
    rod_closure_m: 3.545400639737295e-10
    friction_cone_N: 1.963290136093388e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2857341941129334e-05
    average_torso_yaw_rad: 2.983754206384949e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.668120270665987e-11
    touchdown_foot_height_m: 1.544903094341521e-12
    impact_velocity_xy_mps: 1.191935439237568e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.0761170560490427e-13
  worst_violation: 1.2857341941129334e-05
  forward_simulation:
    pelvis_deviation_m: 1.905909264361382e-05
    swing_foot_deviation_m: 0.00019193764751017264
    forward_sim_deviation_m: 0.00019193764751017264
    integrator_steps: 102
  forward_sim_deviation_m: 0.00019193764751017264
  periodicity_residual: 7.256488601115052e-07
  dynamics_residual_N: 0.2356648951898137
  pair:
    periodicity_a_to_b: 7.256488601115052e-07
    periodicity_b_to_a: 5.744381770256268e-08
    average_sagittal_velocity_mps: -0.3999999999999998
    average_lateral_velocity_mps: 0.20000000000000023
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_20_h_p0_10
step_cost:
  total: 4707.219065823103
  torque: 4601.253752023872
  posture: 105.96531379923051
problem_key: 6bdcec3822d08057
