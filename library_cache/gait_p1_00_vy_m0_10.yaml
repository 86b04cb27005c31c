problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.1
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
iterations: 10
solve_time_s: 9.39713472600124
dynamics_time_s: 2.762691833995632
cost:
  total: 4199.586550105131
  torque: 4061.274892417475
  posture: 138.31165768765666
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.56506645177762e-06
    stance_foot_height_m: 1.2301277807422184e-06
    rod_closure_m: 1.4069612142009191e-10
    friction_cone_N: 1.7412487911638796e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.654113920384567e-06
    average_torso_yaw_rad: 6.441974290637142e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.410430939036081e-11
    touchdown_foot_height_m: 8.072362223110474e-12
    impact_velocity_xy_mps: 1.7955414932657732e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.4026115258711798e-12
  worst_violation: 9.654113920384567e-06
  forward_simulation:
    pelvis_deviation_m: 8.9404342171339e-06
    swing_foot_deviation_m: 6.1025792172235184e-05
    forward_sim_deviation_m: 6.1025792172235184e-05
    integrator_steps: 102
  forward_sim_deviation_m: 6.1025792172235184e-05
  periodicity_residual: 2.528930131973084e-08
  dynamics_residual_N: 0.6560038814079956
  pair:
    periodicity_a_to_b: 2.528930131973084e-08
    periodicity_b_to_a: 2.299355505996914e-08
    average_sagittal_velocity_mps: 1.0000000000000009
    average_lateral_velocity_mps: -0.10000000000000034
    average_sagittal_velocity_error_mps: 8.881784197001252e-16
    average_lateral_velocity_error_mps: 3.3306690738754696e-16
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_p0_10
step_cost:
  total: 4189.354205685553
  torque: 4049.6584261573225
  posture: 139.69577952823016
problem_key: b6baab370cf95c60
