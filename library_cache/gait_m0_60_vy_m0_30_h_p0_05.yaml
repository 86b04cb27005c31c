problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.3
  step_height_m: 0.05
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
iterations: 29
solve_time_s: 36.70599767599924
dynamics_time_s: 10.84603338297893
cost:
  total: 4306.9451891608205
  torque: 4144.751903822471
  posture: 162.19328533834926
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.478755646503905e-06
    stance_foot_height_m: 1.0756531075156728e-06
    rod_closure_m: 2.2521340348191643e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1937564908448439e-05
    average_torso_yaw_rad: 3.831185115053641e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.086990367012354e-11
    touchdown_foot_height_m: 6.374144267962123e-12
    impact_velocity_xy_mps: 2.574047641701327e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.1189716647995738e-12
  worst_violation: 1.1937564908448439e-05
  forward_simulation:
    pelvis_deviation_m: 1.656567017352983e-05
    swing_foot_deviation_m: 0.00015274869417807637
    forward_sim_deviation_m: 0.00015274869417807637
    integrator_steps: 102
  forward_sim_deviation_m: 0.00015274869417807637
  periodicity_residual: 1.2637706026108475e-07
  dynamics_residual_N: 0.4151050297294141
  pair:
    periodicity_a_to_b: 2.4975892465306515e-08
    periodicity_b_to_a: 1.2637706026108475e-07
    average_sagittal_velocity_mps: -0.6000000000000013
    average_lateral_velocity_mps: -0.29999999999999916
    average_sagittal_velocity_error_mps: 1.3322676295501878e-15
    average_lateral_velocity_error_mps: 8.326672684688674e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_30_h_p0_05
step_cost:
  total: 4230.546540770297
  torque: 4074.252209089245
  posture: 156.2943316810524
problem_key: 4e9e7c6c33643360
