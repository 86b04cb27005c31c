problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.2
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
iterations: 9
solve_time_s: 8.192081503999361
dynamics_time_s: 2.4421083419874776
cost:
  total: 4114.685984933648
  torque: 4034.403943213582
  posture: 80.28204172006555
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6081324152178444e-06
    stance_foot_height_m: 9.31095691471262e-07
    rod_closure_m: 9.588585481168366e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.475665285380905e-06
    average_torso_yaw_rad: 2.913506207626493e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.581453482611271e-11
    touchdown_foot_height_m: 4.9868026374966234e-12
    impact_velocity_xy_mps: 6.8556703283068066e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.042810365310288e-14
  worst_violation: 7.475665285380905e-06
  forward_simulation:
    pelvis_deviation_m: 9.182226797212742e-06
    swing_foot_deviation_m: 8.985270715969088e-05
    forward_sim_deviation_m: 8.985270715969088e-05
    integrator_steps: 99
  forward_sim_deviation_m: 8.985270715969088e-05
  periodicity_residual: 1.693004267333542e-08
  dynamics_residual_N: 0.1741773339120627
  pair:
    periodicity_a_to_b: 1.4587815684585781e-08
    periodicity_b_to_a: 1.693004267333542e-08
    average_sagittal_velocity_mps: -0.19999999999999998
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_20_h_m0_05
step_cost:
  total: 4030.49820443411
  torque: 3952.555774210331
  posture: 77.94243022377893
problem_key: ea1c07f31ee126f4
