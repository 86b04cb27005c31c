problem:
  speed_mps: 0.7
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
solve_time_s: 5.514060753001104
dynamics_time_s: 1.6765737419955258
cost:
  total: 3920.0545737814496
  torque: 3791.9955203675604
  posture: 128.0590534138892
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.989344213797206e-06
    stance_foot_height_m: 9.2685762877881e-07
    rod_closure_m: 1.1920919806840402e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 3.311033548825115e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.528337512844507e-06
    average_torso_yaw_rad: 5.542710200035807e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.176999927657187e-11
    touchdown_foot_height_m: 9.306125314800795e-12
    impact_velocity_xy_mps: 3.0024593922206577e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 8.881784197001252e-16
    unit_quaternion: 1.6275869541004795e-13
  worst_violation: 3.311033548825115e-05
  forward_simulation:
    pelvis_deviation_m: 7.813360418132344e-06
    swing_foot_deviation_m: 4.1518991020072894e-05
    forward_sim_deviation_m: 4.1518991020072894e-05
    integrator_steps: 215
  forward_sim_deviation_m: 4.1518991020072894e-05
  periodicity_residual: 1.788605530350651e-08
  dynamics_residual_N: 0.4886445680969924
initial_guess: warm-primal-dual
problem_key: befb0205c6287273
