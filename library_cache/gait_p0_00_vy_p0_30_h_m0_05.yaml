problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.3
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
iterations: 9
solve_time_s: 5.757419697998557
dynamics_time_s: 1.5356213489576476
cost:
  total: 4300.66845683159
  torque: 4185.078989059089
  posture: 115.58946777250156
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.1052716519680557e-06
    stance_foot_height_m: 1.0665639429349727e-06
    rod_closure_m: 1.0730449861995339e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.950860464677899e-06
    average_torso_yaw_rad: 2.872087670713038e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.191302289101296e-10
    touchdown_foot_height_m: 1.9593028588449357e-11
    impact_velocity_xy_mps: 1.6392331936287974e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.446754158811018e-13
  worst_violation: 6.950860464677899e-06
  forward_simulation:
    pelvis_deviation_m: 8.135750255739536e-06
    swing_foot_deviation_m: 8.507193745975411e-05
    forward_sim_deviation_m: 8.507193745975411e-05
    integrator_steps: 100
  forward_sim_deviation_m: 8.507193745975411e-05
  periodicity_residual: 1.7120675654958006e-08
  dynamics_residual_N: 0.16135602368951396
  pair:
    periodicity_a_to_b: 1.4366179579283767e-08
    periodicity_b_to_a: 1.7120675654958006e-08
    average_sagittal_velocity_mps: 1.734723475976807e-16
    average_lateral_velocity_mps: 0.30000000000000016
    average_sagittal_velocity_error_mps: 1.734723475976807e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_30_h_m0_05
step_cost:
  total: 4130.384387277948
  torque: 4017.367907223229
  posture: 113.01648005471894
problem_key: e5a68d80ba81bfe0
