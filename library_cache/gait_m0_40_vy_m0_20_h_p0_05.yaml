problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.2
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
iterations: 21
solve_time_s: 13.9130267799992
dynamics_time_s: 4.848556899043615
cost:
  total: 4209.688293468038
  torque: 4111.043669597675
  posture: 98.64462387036258
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4969360956639264e-06
    stance_foot_height_m: 7.92715039832359e-07
    rod_closure_m: 1.9983570354042968e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.598554866158074e-06
    average_torso_yaw_rad: 2.830004994773148e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.0308374658311644e-10
    touchdown_foot_height_m: 1.8735117623958075e-11
    impact_velocity_xy_mps: 2.405652343995257e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.12527822802167e-12
  worst_violation: 9.598554866158074e-06
  forward_simulation:
    pelvis_deviation_m: 1.7276562233577845e-05
    swing_foot_deviation_m: 0.00014807654607203896
    forward_sim_deviation_m: 0.00014807654607203896
    integrator_steps: 100
  forward_sim_deviation_m: 0.00014807654607203896
  periodicity_residual: 3.484154361688141e-07
  dynamics_residual_N: 0.23634254113229503
  pair:
    periodicity_a_to_b: 5.08120712172655e-08
    periodicity_b_to_a: 3.484154361688141e-07
    average_sagittal_velocity_mps: -0.3999999999999969
    average_lateral_velocity_mps: -0.20000000000000115
    average_sagittal_velocity_error_mps: 3.1086244689504383e-15
    average_lateral_velocity_error_mps: 1.1379786002407855e-15
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_20_h_p0_05
step_cost:
  total: 4140.09936509998
  torque: 4044.506922647482
  posture: 95.5924424524979
problem_key: f260a5695c5a50ca
