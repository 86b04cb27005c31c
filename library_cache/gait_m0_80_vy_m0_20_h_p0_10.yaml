problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.2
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
iterations: 45
solve_time_s: 21.17084342999442
dynamics_time_s: 5.701795210967248
cost:
  total: 4788.637752481951
  torque: 4640.557024805983
  posture: 148.0807276759678
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.0402461571044093e-06
    stance_foot_height_m: 2.2079433395841286e-06
    rod_closure_m: 3.3587710390747816e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4621523935753465e-05
    average_torso_yaw_rad: 4.772079330035272e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.117685802521636e-13
    touchdown_foot_height_m: 7.428641035645001e-13
    impact_velocity_xy_mps: 1.8451906669270102e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2656542480726785e-14
  worst_violation: 1.4621523935753465e-05
  forward_simulation:
    pelvis_deviation_m: 2.097171160036559e-05
    swing_foot_deviation_m: 0.00023285427832970654
    forward_sim_deviation_m: 0.00023285427832970654
    integrator_steps: 103
  forward_sim_deviation_m: 0.00023285427832970654
  periodicity_residual: 2.0283327140102614e-06
  dynamics_residual_N: 0.4459144263240091
  pair:
    periodicity_a_to_b: 2.56069001558501e-08
    periodicity_b_to_a: 2.0283327140102614e-06
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: -0.2000000000000002
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.942890293094024e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_20_h_p0_10
step_cost:
  total: 4728.549867019907
  torque: 4585.071460815735
  posture: 143.47840620417156
problem_key: be0809de713a6ba9
