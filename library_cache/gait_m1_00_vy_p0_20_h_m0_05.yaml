problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.2
  step_height_m: -0.05
  step_time_s: 0.4
  num_knots: 11
  refined_end_intervals: 2
  collocation: lobatto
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
    cold_start: auto
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    banded_stage_mu_init: 1.0e-07
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 14
solve_time_s: 3.591377756005386
dynamics_time_s: 0.887501544006227
cost:
  total: 4300.184403301395
  torque: 4144.016953039843
  posture: 156.16745026155158
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.8815606523531203e-07
    stance_foot_height_m: 1.8815748883960204e-07
    rod_closure_m: 8.428358011514092e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5883421917513685e-07
    average_torso_yaw_rad: 2.8489826385297463e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8784723493488148e-11
    touchdown_foot_height_m: 1.6726411922185491e-12
    impact_velocity_xy_mps: 1.255786447051932e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.327471962526033e-15
  worst_violation: 2.8489826385297463e-07
  forward_simulation:
    pelvis_deviation_m: 3.8879543049028515e-07
    swing_foot_deviation_m: 1.770226088319245e-06
    forward_sim_deviation_m: 1.770226088319245e-06
    integrator_steps: 99
  forward_sim_deviation_m: 1.770226088319245e-06
  periodicity_residual: 4.200187753156115e-09
  dynamics_residual_N: 0.07356829053935598
  pair:
    periodicity_a_to_b: 3.889506716703295e-09
    periodicity_b_to_a: 4.200187753156115e-09
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.19999999999999996
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_20_h_m0_05
step_cost:
  total: 4273.712548974648
  torque: 4117.00609174631
  posture: 156.70645722833785
problem_key: 94a67726a6616043
