problem:
  speed_mps: 0.4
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
iterations: 27
solve_time_s: 7.975191641999118
dynamics_time_s: 2.7861139239612385
cost:
  total: 3744.907323818273
  torque: 3626.3524208860294
  posture: 118.55490293224373
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6235542765058453e-06
    stance_foot_height_m: 5.660587115222104e-07
    rod_closure_m: 1.3464418469055772e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.681859358012538e-06
    average_torso_yaw_rad: 4.2103980226241254e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.540816808524525e-11
    touchdown_foot_height_m: 5.818054371609094e-12
    impact_velocity_xy_mps: 2.4619500882394618e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.6645352591003757e-15
    unit_quaternion: 2.7922109069322687e-12
  worst_violation: 9.681859358012538e-06
  forward_simulation:
    pelvis_deviation_m: 7.211749709226365e-06
    swing_foot_deviation_m: 3.6928067845355245e-05
    forward_sim_deviation_m: 3.6928067845355245e-05
    integrator_steps: 211
  forward_sim_deviation_m: 3.6928067845355245e-05
  periodicity_residual: 1.7140814545513194e-08
  dynamics_residual_N: 0.3387769711057409
initial_guess: warm-primal-dual
problem_key: b32a7892c8993acb
