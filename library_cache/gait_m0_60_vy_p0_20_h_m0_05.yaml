problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.2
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
iterations: 14
solve_time_s: 8.935853465998662
dynamics_time_s: 2.4640975500369677
cost:
  total: 4070.7836733885615
  torque: 3923.29832307189
  posture: 147.4853503166712
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5394048881386957e-06
    stance_foot_height_m: 1.5394042037764066e-06
    rod_closure_m: 1.192050902432129e-10
    friction_cone_N: 1.8884137641532477e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.046273717528377e-05
    average_torso_yaw_rad: 4.0940823007207684e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.773800466671019e-11
    touchdown_foot_height_m: 2.4532598175142084e-12
    impact_velocity_xy_mps: 1.2671322324742107e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.5091040356528538e-14
  worst_violation: 1.046273717528377e-05
  forward_simulation:
    pelvis_deviation_m: 9.855759368651377e-06
    swing_foot_deviation_m: 0.00011507353635836843
    forward_sim_deviation_m: 0.00011507353635836843
    integrator_steps: 101
  forward_sim_deviation_m: 0.00011507353635836843
  periodicity_residual: 1.718315723042707e-07
  dynamics_residual_N: 0.23586591955209535
  pair:
    periodicity_a_to_b: 1.718315723042707e-07
    periodicity_b_to_a: 2.419534542164037e-08
    average_sagittal_velocity_mps: -0.6
    average_lateral_velocity_mps: 0.20000000000000018
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_20_h_m0_05
step_cost:
  total: 4042.0031383463725
  torque: 3893.7881382079518
  posture: 148.2150001384206
problem_key: a19f67103dfefbb4
