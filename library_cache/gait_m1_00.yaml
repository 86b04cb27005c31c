problem:
  speed_mps: -1.0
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
iterations: 21
solve_time_s: 4.613215911000225
dynamics_time_s: 1.022066277003887
cost:
  total: 3948.232461683721
  torque: 3832.1530601682607
  posture: 116.07940151546
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.035540118624669e-05
    stance_foot_height_m: 8.150686064113677e-06
    rod_closure_m: 8.953445762571732e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 5.401180621866786e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.464262340240033e-05
    average_torso_yaw_rad: 8.860056088539486e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0927184372179634e-12
    touchdown_foot_height_m: 2.2601885640849417e-11
    impact_velocity_xy_mps: 9.301639181114041e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.8758329878874065e-11
  worst_violation: 7.464262340240033e-05
  forward_simulation:
    pelvis_deviation_m: 0.0001460425737178468
    swing_foot_deviation_m: 0.002007025300856392
    forward_sim_deviation_m: 0.002007025300856392
    integrator_steps: 193
  forward_sim_deviation_m: 0.002007025300856392
  periodicity_residual: 1.7180037392705572e-09
  dynamics_residual_N: 3.7093980547570133
initial_guess: warm-primal-dual
problem_key: a5fca593b540d257
