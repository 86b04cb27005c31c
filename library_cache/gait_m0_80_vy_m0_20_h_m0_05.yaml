problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.2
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
iterations: 12
solve_time_s: 5.176858160004485
dynamics_time_s: 1.5406655330298236
cost:
  total: 4164.891100556055
  torque: 4012.640590729954
  posture: 152.2505098261005
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.668144195069888e-06
    stance_foot_height_m: 1.8875271462007182e-06
    rod_closure_m: 1.432777230192528e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.800684758274229e-06
    average_torso_yaw_rad: 4.84238742292243e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.505066543189781e-12
    touchdown_foot_height_m: 1.103388214129808e-12
    impact_velocity_xy_mps: 2.8130275886439904e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1546319456101628e-14
  worst_violation: 9.800684758274229e-06
  forward_simulation:
    pelvis_deviation_m: 1.1142350499155444e-05
    swing_foot_deviation_m: 0.0001369879197176753
    forward_sim_deviation_m: 0.0001369879197176753
    integrator_steps: 101
  forward_sim_deviation_m: 0.0001369879197176753
  periodicity_residual: 9.203120757139693e-07
  dynamics_residual_N: 0.42924718916623306
  pair:
    periodicity_a_to_b: 2.3618695610405638e-08
    periodicity_b_to_a: 9.203120757139693e-07
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: -0.1999999999999999
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_20_h_m0_05
step_cost:
  total: 4191.105917598009
  torque: 4039.3438218265665
  posture: 151.76209577144215
problem_key: 71a836a9eef41354
