problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.3
  step_height_m: 0.05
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
iterations: 12
solve_time_s: 9.191573398995388
dynamics_time_s: 2.4841909799870336
cost:
  total: 4397.510281827968
  torque: 4234.037119422228
  posture: 163.4731624057415
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.476470999574932e-06
    stance_foot_height_m: 1.0520705401792507e-06
    rod_closure_m: 2.0697932257007778e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0996365712621806e-05
    average_torso_yaw_rad: 4.5123117414867103e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5289544258619228e-12
    touchdown_foot_height_m: 1.1300849145357006e-11
    impact_velocity_xy_mps: 4.426718713812505e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6027845717303535e-11
  worst_violation: 1.0996365712621806e-05
  forward_simulation:
    pelvis_deviation_m: 9.94142066022535e-06
    swing_foot_deviation_m: 8.00497252268641e-05
    forward_sim_deviation_m: 8.00497252268641e-05
    integrator_steps: 101
  forward_sim_deviation_m: 8.00497252268641e-05
  periodicity_residual: 3.17413744177486e-08
  dynamics_residual_N: 0.4740777240113907
  pair:
    periodicity_a_to_b: 1.9213096003056762e-08
    periodicity_b_to_a: 3.17413744177486e-08
    average_sagittal_velocity_mps: 0.5999999999999914
    average_lateral_velocity_mps: 0.3000000000000032
    average_sagittal_velocity_error_mps: 8.548717289613705e-15
    average_lateral_velocity_error_mps: 3.219646771412954e-15
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_30_h_p0_05
step_cost:
  total: 4447.990781617083
  torque: 4287.779301528302
  posture: 160.21148008878038
problem_key: 3881e9505374ec25
