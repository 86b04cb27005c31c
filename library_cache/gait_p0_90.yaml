problem:
  speed_mps: 0.9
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
iterations: 22
solve_time_s: 6.683421158999408
dynamics_time_s: 4.088873745014098
cost:
  total: 3816.9039682301423
  torque: 3691.708658087067
  posture: 125.19531014307557
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3027551872935028e-05
    stance_foot_height_m: 9.06608988636426e-06
    rod_closure_m: 4.21270129891127e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 6.604256080258719e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.999241898785308e-05
    average_torso_yaw_rad: 5.993214217199679e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.239959189434388e-11
    touchdown_foot_height_m: 4.158555444444545e-12
    impact_velocity_xy_mps: 8.717582211659192e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 7.771561172376096e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 9.392486788328824e-14
  worst_violation: 7.999241898785308e-05
  forward_simulation:
    pelvis_deviation_m: 8.583152935387842e-05
    swing_foot_deviation_m: 0.002413093885269261
    forward_sim_deviation_m: 0.002413093885269261
    integrator_steps: 177
  forward_sim_deviation_m: 0.002413093885269261
  periodicity_residual: 1.2062795207157251e-11
  dynamics_residual_N: 3.020118255366528
initial_guess: warm-primal-dual
problem_key: bdab22fac1af48d4
