problem:
  speed_mps: -0.5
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
iterations: 26
solve_time_s: 7.676294662000146
dynamics_time_s: 4.557707537995611
cost:
  total: 3592.884226284962
  torque: 3480.459708100025
  posture: 112.42451818493679
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.6407286296367682e-05
    stance_foot_height_m: 7.5687778915700665e-06
    rod_closure_m: 4.213586146661896e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 7.533244030882846e-06
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.147469567355906e-05
    average_torso_yaw_rad: 1.0830746189412644e-06
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1414145475782198e-13
    touchdown_foot_height_m: 1.0741060818553194e-12
    impact_velocity_xy_mps: 9.071828011020244e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.4432899320127035e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.2563283746658271e-12
  worst_violation: 8.147469567355906e-05
  forward_simulation:
    pelvis_deviation_m: 0.00029180069484793005
    swing_foot_deviation_m: 0.00304599821542624
    forward_sim_deviation_m: 0.00304599821542624
    integrator_steps: 196
  forward_sim_deviation_m: 0.00304599821542624
  periodicity_residual: 2.1405649475170208e-10
  dynamics_residual_N: 4.749329285385258
initial_guess: warm-primal-dual
problem_key: 53cbd17fef48f196
