problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.1
  step_height_m: -0.05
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
iterations: 10
solve_time_s: 6.461410167001304
dynamics_time_s: 1.7417922409877065
cost:
  total: 4051.455801169604
  torque: 3981.705197924395
  posture: 69.75060324520845
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.921265454439159e-06
    stance_foot_height_m: 7.025544037850273e-07
    rod_closure_m: 1.0624034985085018e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.945299638088865e-06
    average_torso_yaw_rad: 2.3551275141011122e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3937948705294904e-11
    touchdown_foot_height_m: 1.611773214893475e-12
    impact_velocity_xy_mps: 3.530354827918636e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.659739592076221e-15
  worst_violation: 8.945299638088865e-06
  forward_simulation:
    pelvis_deviation_m: 9.735243118350292e-06
    swing_foot_deviation_m: 8.311203296008716e-05
    forward_sim_deviation_m: 8.311203296008716e-05
    integrator_steps: 100
  forward_sim_deviation_m: 8.311203296008716e-05
  periodicity_residual: 1.7293018073072375e-08
  dynamics_residual_N: 0.14424255770066274
  pair:
    periodicity_a_to_b: 1.7293018073072375e-08
    periodicity_b_to_a: 1.5034655409529307e-08
    average_sagittal_velocity_mps: 1.734723475976807e-17
    average_lateral_velocity_mps: -0.10000000000000002
    average_sagittal_velocity_error_mps: 1.734723475976807e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_p0_10_h_m0_05
step_cost:
  total: 4088.5079059355753
  torque: 4017.7421952196023
  posture: 70.76571071597283
problem_key: 80b7a20885b8842d
