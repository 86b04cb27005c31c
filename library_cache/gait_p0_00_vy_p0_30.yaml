problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.3
  step_height_m: 0.0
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
iterations: 11
solve_time_s: 8.400365255998622
dynamics_time_s: 2.660073266008112
cost:
  total: 4003.490514064402
  torque: 3898.3462586686082
  posture: 105.14425539579328
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.74123309187968e-06
    stance_foot_height_m: 4.7143131596399934e-07
    rod_closure_m: 1.1822109957648763e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.262303504100476e-06
    average_torso_yaw_rad: 2.806478697882169e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.1765466515428696e-10
    touchdown_foot_height_m: 2.1668271343866508e-11
    impact_velocity_xy_mps: 2.323287395800122e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.384337337626221e-11
  worst_violation: 8.262303504100476e-06
  forward_simulation:
    pelvis_deviation_m: 1.167985613657731e-05
    swing_foot_deviation_m: 9.18647339203456e-05
    forward_sim_deviation_m: 9.18647339203456e-05
    integrator_steps: 99
  forward_sim_deviation_m: 9.18647339203456e-05
  periodicity_residual: 2.429338596954267e-08
  dynamics_residual_N: 0.1855757018735229
  pair:
    periodicity_a_to_b: 1.4475776688449571e-08
    periodicity_b_to_a: 2.429338596954267e-08
    average_sagittal_velocity_mps: 1.474514954580286e-15
    average_lateral_velocity_mps: 0.2999999999999936
    average_sagittal_velocity_error_mps: 1.474514954580286e-15
    average_lateral_velocity_error_mps: 6.38378239159465e-15
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_30
step_cost:
  total: 4005.4244960865117
  torque: 3900.9233250339835
  posture: 104.50117105252818
problem_key: fac3796afbf2d462
