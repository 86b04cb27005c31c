problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.1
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
iterations: 10
solve_time_s: 3.1377682410020498
dynamics_time_s: 0.7919262859941227
cost:
  total: 4878.737675664143
  torque: 4731.595979807578
  posture: 147.141695856565
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1331329930485143e-06
    stance_foot_height_m: 2.009580169402836e-06
    rod_closure_m: 2.9942315293851607e-10
    friction_cone_N: 1.167968346756508e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1992336516096897e-05
    average_torso_yaw_rad: 6.045121353991621e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.734232666471764e-11
    touchdown_foot_height_m: 4.409542175842773e-12
    impact_velocity_xy_mps: 9.910630476006599e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.950795411990839e-14
  worst_violation: 1.1992336516096897e-05
  forward_simulation:
    pelvis_deviation_m: 1.3828340278764493e-05
    swing_foot_deviation_m: 8.7807965797163e-05
    forward_sim_deviation_m: 8.7807965797163e-05
    integrator_steps: 101
  forward_sim_deviation_m: 8.7807965797163e-05
  periodicity_residual: 2.0211437856687553e-08
  dynamics_residual_N: 0.6120885665377394
  pair:
    periodicity_a_to_b: 2.0211437856687553e-08
    periodicity_b_to_a: 1.8636328036336636e-08
    average_sagittal_velocity_mps: 0.7999999999999998
    average_lateral_velocity_mps: -0.09999999999999996
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_p0_10_h_p0_10
step_cost:
  total: 4870.930477811383
  torque: 4721.379976136761
  posture: 149.55050167462156
problem_key: 0fcc37acc22d9fa4
