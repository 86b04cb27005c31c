problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.0
  step_height_m: 0.0
  step_time_s: 0.4
  num_knots: 18
  refined_end_intervals: 2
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
  lift_off_pitch_rate: true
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
iterations: 23
solve_time_s: 5.82051308500013
dynamics_time_s: 1.8849340920023678
cost:
  total: 4036.9170412011676
  torque: 3905.640241446726
  posture: 131.2767997544417
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.614702240805178e-06
    stance_foot_height_m: 1.2814442023750816e-06
    rod_closure_m: 1.8791679323726385e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 5.813848382854592e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.915687684149838e-06
    average_torso_yaw_rad: 2.655385384665865e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.325862115643446e-13
    touchdown_foot_height_m: 7.083431063925616e-13
    impact_velocity_xy_mps: 7.871966967165633e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 6.661338147750939e-16
    unit_quaternion: 3.1730174043786974e-13
  worst_violation: 5.813848382854592e-05
  forward_simulation:
    pelvis_deviation_m: 1.5097128419118331e-05
    swing_foot_deviation_m: 0.00020373862274493523
    forward_sim_deviation_m: 0.00020373862274493523
    integrator_steps: 235
  forward_sim_deviation_m: 0.00020373862274493523
  periodicity_residual: 3.404379292359927e-08
  dynamics_residual_N: 0.42105137595764397
initial_guess: warm-primal-dual
problem_key: 97f6b245e70087b1
