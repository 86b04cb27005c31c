problem:
  speed_mps: 0.6
  step_time_s: 0.4
  num_knots: 16
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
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
    warm_start_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 35
solve_time_s: 4.802842045999569
dynamics_time_s: 1.1468169749978188
cost:
  total: 3639.5417811189254
  torque: 3518.1013439293342
  posture: 121.44043718959105
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1610192407668363e-05
    stance_foot_height_m: 6.52428451294873e-06
    rod_closure_m: 3.134710269137031e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 4.2470806113359405e-06
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.480300862474402e-05
    average_torso_yaw_rad: 4.7307377783580365e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.519252335039506e-14
    touchdown_foot_height_m: 4.242786677544075e-13
    impact_velocity_xy_mps: 1.1760661888793322e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.33288951992472e-13
  worst_violation: 6.480300862474402e-05
  forward_simulation:
    pelvis_deviation_m: 7.654691585738442e-05
    swing_foot_deviation_m: 0.0017729662378019203
    forward_sim_deviation_m: 0.0017729662378019203
    integrator_steps: 203
  forward_sim_deviation_m: 0.0017729662378019203
  periodicity_residual: 2.007505273127208e-12
  dynamics_residual_N: 1.7113033817635692
initial_guess: warm-primal-dual
problem_key: c1a408208b6ac95b
