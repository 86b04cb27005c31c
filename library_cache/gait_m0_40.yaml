problem:
  speed_mps: -0.4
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
iterations: 25
solve_time_s: 6.275670432998595
dynamics_time_s: 1.9802749279988348
cost:
  total: 3684.222204439949
  torque: 3563.822595671496
  posture: 120.39960876845316
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2591933116479215e-06
    stance_foot_height_m: 4.2410596207131945e-07
    rod_closure_m: 1.33426047987939e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.62437106486628e-06
    average_torso_yaw_rad: 3.99801949657933e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0061077899513978e-12
    touchdown_foot_height_m: 5.154418558639406e-13
    impact_velocity_xy_mps: 5.192513086171857e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 8.881784197001252e-16
    unit_quaternion: 1.7852386235972517e-13
  worst_violation: 9.62437106486628e-06
  forward_simulation:
    pelvis_deviation_m: 8.954101642845354e-06
    swing_foot_deviation_m: 8.795856793552004e-05
    forward_sim_deviation_m: 8.795856793552004e-05
    integrator_steps: 224
  forward_sim_deviation_m: 8.795856793552004e-05
  periodicity_residual: 2.2554865974910854e-08
  dynamics_residual_N: 0.20901204405647178
initial_guess: warm-primal-dual
problem_key: b3cecec9f9e83f46
