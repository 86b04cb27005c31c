problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.1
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
iterations: 11
solve_time_s: 5.277141379003297
dynamics_time_s: 1.4246114749548724
cost:
  total: 4065.817106460823
  torque: 3990.460490401485
  posture: 75.35661605933876
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.29453540262492e-06
    stance_foot_height_m: 8.159208726224443e-07
    rod_closure_m: 9.024281322211891e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.34437419064215e-06
    average_torso_yaw_rad: 2.1853307638854992e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8687649547998744e-11
    touchdown_foot_height_m: 1.7740323099424415e-12
    impact_velocity_xy_mps: 8.000408061731301e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.885780586188048e-14
  worst_violation: 8.34437419064215e-06
  forward_simulation:
    pelvis_deviation_m: 7.369015195828472e-06
    swing_foot_deviation_m: 4.789439839799565e-05
    forward_sim_deviation_m: 4.789439839799565e-05
    integrator_steps: 100
  forward_sim_deviation_m: 4.789439839799565e-05
  periodicity_residual: 1.957705875188509e-08
  dynamics_residual_N: 0.22264087457400805
  pair:
    periodicity_a_to_b: 1.7034581301089702e-08
    periodicity_b_to_a: 1.957705875188509e-08
    average_sagittal_velocity_mps: 0.2000000000000001
    average_lateral_velocity_mps: 0.09999999999999999
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_m0_10_h_m0_05
step_cost:
  total: 4031.452098389958
  torque: 3957.012312436671
  posture: 74.43978595328707
problem_key: dad852b555216a28
