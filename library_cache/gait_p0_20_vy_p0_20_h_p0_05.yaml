problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.2
  step_height_m: 0.05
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
iterations: 11
solve_time_s: 2.7249822599987965
dynamics_time_s: 0.6403380869887769
cost:
  total: 4278.991570368929
  torque: 4197.5576381438295
  posture: 81.43393222510079
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.495414716147565e-08
    stance_foot_height_m: 6.380998113231229e-08
    rod_closure_m: 5.607037056876152e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.156287078478624e-07
    average_torso_yaw_rad: 3.2475112543941306e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.168748024426185e-10
    touchdown_foot_height_m: 1.1622168505365238e-11
    impact_velocity_xy_mps: 2.4610575648795555e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.50350909079134e-14
  worst_violation: 3.2475112543941306e-07
  forward_simulation:
    pelvis_deviation_m: 1.2193938658295718e-07
    swing_foot_deviation_m: 2.873721152641167e-06
    forward_sim_deviation_m: 2.873721152641167e-06
    integrator_steps: 113
  forward_sim_deviation_m: 2.873721152641167e-06
  periodicity_residual: 4.133267950123809e-09
  dynamics_residual_N: 0.04065367108828699
  pair:
    periodicity_a_to_b: 4.133267950123809e-09
    periodicity_b_to_a: 4.0875562934417076e-09
    average_sagittal_velocity_mps: 0.20000000000000012
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_20_h_p0_05
step_cost:
  total: 4367.2743519224205
  torque: 4284.330335223781
  posture: 82.9440166986397
problem_key: 10b3504a10234e1a
