problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.1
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
iterations: 30
solve_time_s: 35.6494188459983
dynamics_time_s: 8.716113851951377
cost:
  total: 4332.437504912865
  torque: 4197.411975595406
  posture: 135.02552931745862
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.781767270517265e-06
    stance_foot_height_m: 1.4937126732797457e-06
    rod_closure_m: 3.018147953781636e-10
    friction_cone_N: 1.8994694381217098e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.210468620130147e-05
    average_torso_yaw_rad: 4.892425294381574e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.939131629958521e-12
    touchdown_foot_height_m: 5.780098621954721e-13
    impact_velocity_xy_mps: 1.6524281942764674e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.352873534367973e-14
  worst_violation: 1.210468620130147e-05
  forward_simulation:
    pelvis_deviation_m: 1.731758372802865e-05
    swing_foot_deviation_m: 0.0002280115498303329
    forward_sim_deviation_m: 0.0002280115498303329
    integrator_steps: 101
  forward_sim_deviation_m: 0.0002280115498303329
  periodicity_residual: 1.6623174281527042e-07
  dynamics_residual_N: 0.45173485553238457
  pair:
    periodicity_a_to_b: 1.6623174281527042e-07
    periodicity_b_to_a: 2.7013676850984325e-08
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.09999999999999995
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_80_vy_m0_10_h_p0_05
step_cost:
  total: 4360.263247899204
  torque: 4223.241954371292
  posture: 137.0212935279111
problem_key: 4c39620888120b65
