problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.1
  step_height_m: -0.1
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
solve_time_s: 4.507404366995615
dynamics_time_s: 1.3423096059486852
cost:
  total: 4304.063267935946
  torque: 4226.369605372473
  posture: 77.69366256347226
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4603932033396827e-06
    stance_foot_height_m: 1.3491505737595055e-06
    rod_closure_m: 1.0466094657601843e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.713133770108042e-06
    average_torso_yaw_rad: 2.656822369005436e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2840957423099249e-10
    touchdown_foot_height_m: 1.1429329704881752e-11
    impact_velocity_xy_mps: 1.1276397784282244e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.43689570931383e-14
  worst_violation: 8.713133770108042e-06
  forward_simulation:
    pelvis_deviation_m: 8.309170631140337e-06
    swing_foot_deviation_m: 7.805855694538538e-05
    forward_sim_deviation_m: 7.805855694538538e-05
    integrator_steps: 99
  forward_sim_deviation_m: 7.805855694538538e-05
  periodicity_residual: 1.811102470772319e-08
  dynamics_residual_N: 0.16675226364138496
  pair:
    periodicity_a_to_b: 1.811102470772319e-08
    periodicity_b_to_a: 1.754545161936072e-08
    average_sagittal_velocity_mps: -0.19999999999999998
    average_lateral_velocity_mps: 0.10000000000000002
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_m0_10_h_m0_10
step_cost:
  total: 4271.271663509749
  torque: 4194.830325436938
  posture: 76.44133807280978
problem_key: 7fd6ff94b20c6a11
