problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.2
  step_height_m: 0.0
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
iterations: 16
solve_time_s: 5.780861008999636
dynamics_time_s: 1.490044621983543
cost:
  total: 3794.350210683171
  torque: 3650.0193076144506
  posture: 144.33090306872057
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5921205662183802e-07
    stance_foot_height_m: 7.635936772470986e-08
    rod_closure_m: 4.150535470870409e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.093374540521171e-07
    average_torso_yaw_rad: 4.20036329583655e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5631690132065467e-12
    touchdown_foot_height_m: 3.051725538938399e-13
    impact_velocity_xy_mps: 9.96202252634415e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.103828801926284e-15
  worst_violation: 4.20036329583655e-07
  forward_simulation:
    pelvis_deviation_m: 4.526860024821187e-08
    swing_foot_deviation_m: 2.2770536931597223e-06
    forward_sim_deviation_m: 2.2770536931597223e-06
    integrator_steps: 105
  forward_sim_deviation_m: 2.2770536931597223e-06
  periodicity_residual: 4.257483643410609e-09
  dynamics_residual_N: 0.09011731220405039
  pair:
    periodicity_a_to_b: 4.0237029819145675e-09
    periodicity_b_to_a: 4.257483643410609e-09
    average_sagittal_velocity_mps: -0.5999999999999998
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_20
step_cost:
  total: 3837.7161169000237
  torque: 3690.216347916054
  posture: 147.49976898396966
problem_key: 18cfe3c75889ae6f
