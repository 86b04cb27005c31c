problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.3
  step_height_m: -0.1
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
iterations: 23
solve_time_s: 16.585262499000237
dynamics_time_s: 4.935785134039179
cost:
  total: 4422.936243945251
  torque: 4309.903231145858
  posture: 113.03301279939342
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.302931662977569e-07
    stance_foot_height_m: 1.2474277992502447e-07
    rod_closure_m: 7.935463397501508e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.598700631414403e-07
    average_torso_yaw_rad: 3.1923960477735214e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.0721344279774585e-12
    touchdown_foot_height_m: 9.765799280359033e-13
    impact_velocity_xy_mps: 7.666305090747727e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2212453270876722e-14
  worst_violation: 3.1923960477735214e-07
  forward_simulation:
    pelvis_deviation_m: 2.1092736604374284e-07
    swing_foot_deviation_m: 8.188865454524593e-07
    forward_sim_deviation_m: 8.188865454524593e-07
    integrator_steps: 103
  forward_sim_deviation_m: 8.188865454524593e-07
  periodicity_residual: 3.9236660032138104e-09
  dynamics_residual_N: 0.11247988307530221
  pair:
    periodicity_a_to_b: 3.9236660032138104e-09
    periodicity_b_to_a: 3.597830922075218e-09
    average_sagittal_velocity_mps: -0.3999999999999998
    average_lateral_velocity_mps: -0.30000000000000004
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_30_h_m0_10
step_cost:
  total: 4529.007412169553
  torque: 4412.807625035681
  posture: 116.19978713387243
problem_key: 2bac846504a1ef10
