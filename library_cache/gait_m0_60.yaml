problem:
  speed_mps: -0.6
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
iterations: 26
solve_time_s: 8.1882421779992
dynamics_time_s: 2.8984162399974593
cost:
  total: 3757.4555434961153
  torque: 3628.105840367465
  posture: 129.3497031286501
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4636237740811575e-06
    stance_foot_height_m: 5.835548340590857e-07
    rod_closure_m: 1.5427981114868317e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.900970662884691e-06
    average_torso_yaw_rad: 5.147944938117387e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.2877053364961146e-12
    touchdown_foot_height_m: 2.973184198840073e-12
    impact_velocity_xy_mps: 5.6286812016859145e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.9976021664879227e-15
    unit_quaternion: 6.7554850602391525e-12
  worst_violation: 9.900970662884691e-06
  forward_simulation:
    pelvis_deviation_m: 1.0037618249179518e-05
    swing_foot_deviation_m: 0.00013000859473891437
    forward_sim_deviation_m: 0.00013000859473891437
    integrator_steps: 225
  forward_sim_deviation_m: 0.00013000859473891437
  periodicity_residual: 2.0487786855927226e-08
  dynamics_residual_N: 0.3329117969815769
initial_guess: warm-primal-dual
problem_key: 3d7d267e30b1ddbf
