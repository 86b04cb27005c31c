problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.2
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
iterations: 17
solve_time_s: 13.633553225001378
dynamics_time_s: 4.084098386039841
cost:
  total: 4940.706993891298
  torque: 4792.3974016191205
  posture: 148.30959227217826
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.359395567531509e-06
    stance_foot_height_m: 3.088666753713054e-06
    rod_closure_m: 4.715469126281846e-10
    friction_cone_N: 2.5837623101264938e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.6122509743168854e-05
    average_torso_yaw_rad: 2.1117348835406925e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.569345320598977e-11
    touchdown_foot_height_m: 3.3958391654209663e-12
    impact_velocity_xy_mps: 1.1610330752365172e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.0650148258027912e-14
  worst_violation: 1.6122509743168854e-05
  forward_simulation:
    pelvis_deviation_m: 2.9652745036134793e-05
    swing_foot_deviation_m: 0.00039284011497240463
    forward_sim_deviation_m: 0.00039284011497240463
    integrator_steps: 103
  forward_sim_deviation_m: 0.00039284011497240463
  periodicity_residual: 1.6072143093071034e-06
  dynamics_residual_N: 0.4020209507171728
  pair:
    periodicity_a_to_b: 1.6072143093071034e-06
    periodicity_b_to_a: 3.0788333216236197e-08
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.20000000000000032
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 3.0531133177191805e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_20_h_p0_10
step_cost:
  total: 5003.101227284067
  torque: 4850.010490428043
  posture: 153.09073685602357
problem_key: 5f5a83b1fbaf223b
