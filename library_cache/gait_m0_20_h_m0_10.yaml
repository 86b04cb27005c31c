problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.0
  step_height_m: -0.1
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
iterations: 11
solve_time_s: 2.136815021003713
dynamics_time_s: 0.6880123789960635
cost:
  total: 4247.458256211026
  torque: 4153.6319805487665
  posture: 93.82627566225993
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5613750987547581e-06
    stance_foot_height_m: 1.3167309217340661e-06
    rod_closure_m: 1.0349454626634724e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.474234786734059e-06
    average_torso_yaw_rad: 2.485565192149363e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.9323112565548045e-12
    touchdown_foot_height_m: 9.278966484060902e-13
    impact_velocity_xy_mps: 1.762331600096978e-13
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.7755575615628914e-17
    unit_quaternion: 4.440892098500626e-16
  worst_violation: 9.474234786734059e-06
  forward_simulation:
    pelvis_deviation_m: 8.2024709986013e-06
    swing_foot_deviation_m: 7.030485015149336e-05
    forward_sim_deviation_m: 7.030485015149336e-05
    integrator_steps: 99
  forward_sim_deviation_m: 7.030485015149336e-05
  periodicity_residual: 1.8477785385107026e-08
  dynamics_residual_N: 0.167701841695294
initial_guess: warm-primal-dual
problem_key: d9475788e4a8196e
