problem:
  speed_mps: 0.0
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
iterations: 13
solve_time_s: 5.855459327001881
dynamics_time_s: 1.4690195410439628
cost:
  total: 3757.886204578128
  torque: 3697.294231085585
  posture: 60.59197349254309
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.9139103660119625e-06
    stance_foot_height_m: 4.889952503195349e-07
    rod_closure_m: 1.3132239740087925e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.98757265506846e-06
    average_torso_yaw_rad: 2.5063514288535397e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.265293013876546e-11
    touchdown_foot_height_m: 3.1776664632943152e-12
    impact_velocity_xy_mps: 3.7076591796747493e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0051959264956167e-12
  worst_violation: 8.98757265506846e-06
  forward_simulation:
    pelvis_deviation_m: 1.109561663682896e-05
    swing_foot_deviation_m: 7.607181113003809e-05
    forward_sim_deviation_m: 7.607181113003809e-05
    integrator_steps: 100
  forward_sim_deviation_m: 7.607181113003809e-05
  periodicity_residual: 1.8699726322957133e-08
  dynamics_residual_N: 0.1488709034813347
  pair:
    periodicity_a_to_b: 1.8699726322957133e-08
    periodicity_b_to_a: 1.5110381168526033e-08
    average_sagittal_velocity_mps: 1.3877787807814457e-16
    average_lateral_velocity_mps: -0.10000000000000116
    average_sagittal_velocity_error_mps: 1.3877787807814457e-16
    average_lateral_velocity_error_mps: 1.1518563880486e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_p0_10
step_cost:
  total: 3755.8352392023767
  torque: 3694.8817978769757
  posture: 60.95344132540098
problem_key: 4ba71ed414bb78c9
