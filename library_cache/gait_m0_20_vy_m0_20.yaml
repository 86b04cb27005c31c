problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.2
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
iterations: 12
solve_time_s: 5.029320982997888
dynamics_time_s: 1.3468012970261043
cost:
  total: 3825.1821531983423
  torque: 3753.401350833945
  posture: 71.78080236439715
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.6929930006663882e-06
    stance_foot_height_m: 4.068176671437329e-07
    rod_closure_m: 1.4380985291495563e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.241089714210434e-06
    average_torso_yaw_rad: 2.7154140692876774e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.891352328796557e-12
    touchdown_foot_height_m: 6.13474548938342e-13
    impact_velocity_xy_mps: 1.666063120797645e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7763568394002505e-14
  worst_violation: 9.241089714210434e-06
  forward_simulation:
    pelvis_deviation_m: 1.1519441149997769e-05
    swing_foot_deviation_m: 0.00010107320775473357
    forward_sim_deviation_m: 0.00010107320775473357
    integrator_steps: 99
  forward_sim_deviation_m: 0.00010107320775473357
  periodicity_residual: 1.7395596296765348e-08
  dynamics_residual_N: 0.12090430562746235
  pair:
    periodicity_a_to_b: 1.7395596296765348e-08
    periodicity_b_to_a: 1.623680240259162e-08
    average_sagittal_velocity_mps: -0.19999999999999998
    average_lateral_velocity_mps: -0.20000000000000007
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_p0_20
step_cost:
  total: 3808.4406495407907
  torque: 3735.725170342818
  posture: 72.71547919797285
problem_key: 3f25c704430babb3
