problem:
  speed_mps: 1.0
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
    exact_mu_init: 0.0001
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
solve_time_s: 6.186418602000231
dynamics_time_s: 3.8512173690032796
cost:
  total: 3970.1250017580946
  torque: 3836.778441260922
  posture: 133.34656049717236
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7044816968500576e-05
    stance_foot_height_m: 1.072428441083878e-05
    rod_closure_m: 3.496088973875544e-10
    friction_cone_N: 6.17485245268945e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 4.712501396664237e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.46903504490783e-05
    average_torso_yaw_rad: 7.573344403487801e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1819946395450995e-13
    touchdown_foot_height_m: 3.9086095471319027e-13
    impact_velocity_xy_mps: 8.43769498715119e-15
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.220446049250313e-16
  worst_violation: 7.46903504490783e-05
  forward_simulation:
    pelvis_deviation_m: 8.531358211458921e-05
    swing_foot_deviation_m: 0.002333040976387203
    forward_sim_deviation_m: 0.002333040976387203
    integrator_steps: 170
  forward_sim_deviation_m: 0.002333040976387203
  periodicity_residual: 1.0436096431476471e-14
  dynamics_residual_N: 3.4561618637595224
initial_guess: warm-primal-dual
problem_key: 055f62a5323b1ebd
