problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.2
  step_height_m: -0.05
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
iterations: 15
solve_time_s: 3.6020464960020036
dynamics_time_s: 0.8571168539783685
cost:
  total: 4198.632330033764
  torque: 4048.09673960341
  posture: 150.53559043035466
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.602544344170287e-07
    stance_foot_height_m: 1.0449464579037615e-07
    rod_closure_m: 6.290334919611951e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.156543126470751e-07
    average_torso_yaw_rad: 3.573519902449855e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.546542668198587e-12
    touchdown_foot_height_m: 7.281952818516402e-13
    impact_velocity_xy_mps: 1.2083154789233053e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.552713678800501e-14
  worst_violation: 3.573519902449855e-07
  forward_simulation:
    pelvis_deviation_m: 7.128313778914379e-07
    swing_foot_deviation_m: 1.360458515542135e-05
    forward_sim_deviation_m: 1.360458515542135e-05
    integrator_steps: 104
  forward_sim_deviation_m: 1.360458515542135e-05
  periodicity_residual: 4.4476942129278996e-09
  dynamics_residual_N: 0.1665361127086733
  pair:
    periodicity_a_to_b: 4.421474519844537e-09
    periodicity_b_to_a: 4.4476942129278996e-09
    average_sagittal_velocity_mps: 0.6000000000000001
    average_lateral_velocity_mps: 0.1999999999999999
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_20_h_m0_05
step_cost:
  total: 4142.304187634534
  torque: 3996.4571739162666
  posture: 145.84701371826768
problem_key: 4308ea9bae844cdf
