problem:
  speed_mps: -0.6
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
iterations: 1
solve_time_s: 3.522247804001381
dynamics_time_s: 0.6662428570198244
cost:
  total: 4682.485004467768
  torque: 4538.664236216835
  posture: 143.8207682509334
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.417189192888136e-06
    stance_foot_height_m: 1.9066416278856746e-06
    rod_closure_m: 3.251139357729471e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3964453967108597e-05
    average_torso_yaw_rad: 4.6486631423165586e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.8185070852756183e-13
    touchdown_foot_height_m: 7.058797990566745e-13
    impact_velocity_xy_mps: 2.4175106361212784e-14
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.4202861936828413e-14
  worst_violation: 1.3964453967108597e-05
  forward_simulation:
    pelvis_deviation_m: 2.0957822173929452e-05
    swing_foot_deviation_m: 0.000210642569834301
    forward_sim_deviation_m: 0.000210642569834301
    integrator_steps: 104
  forward_sim_deviation_m: 0.000210642569834301
  periodicity_residual: 1.6368991730963955e-06
  dynamics_residual_N: 0.3854596703125921
  pair:
    periodicity_a_to_b: 2.497196982531591e-08
    periodicity_b_to_a: 1.6368991730963955e-06
    average_sagittal_velocity_mps: -0.6
    average_lateral_velocity_mps: -0.19999999999999998
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_20_h_p0_10
step_cost:
  total: 4622.766651085721
  torque: 4483.891383678776
  posture: 138.8752674069447
problem_key: 0e2d7dd55ad01f84
