problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.2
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
iterations: 9
solve_time_s: 5.5658191019974765
dynamics_time_s: 1.798929219978163
cost:
  total: 4446.691358614436
  torque: 4361.396167908799
  posture: 85.29519070563597
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.9394057282638997e-06
    stance_foot_height_m: 1.2961906954503388e-06
    rod_closure_m: 9.778577947372469e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.264998229109276e-06
    average_torso_yaw_rad: 2.5599606201672474e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2494212472563425e-11
    touchdown_foot_height_m: 1.3450351943333771e-12
    impact_velocity_xy_mps: 3.983063878720827e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.4424906541753444e-15
  worst_violation: 9.264998229109276e-06
  forward_simulation:
    pelvis_deviation_m: 9.539673129131602e-06
    swing_foot_deviation_m: 0.00010728011267122156
    forward_sim_deviation_m: 0.00010728011267122156
    integrator_steps: 100
  forward_sim_deviation_m: 0.00010728011267122156
  periodicity_residual: 1.699204760230444e-08
  dynamics_residual_N: 0.11241154913269469
  pair:
    periodicity_a_to_b: 1.699204760230444e-08
    periodicity_b_to_a: 1.376379432649344e-08
    average_sagittal_velocity_mps: 1.734723475976807e-17
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 1.734723475976807e-17
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_20_h_m0_10
step_cost:
  total: 4536.870452538421
  torque: 4449.408725570654
  posture: 87.46172696776709
problem_key: a2b34fff8df6b4f1
