problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.0
  step_height_m: -0.1
  step_time_s: 0.4
  num_knots: 18
  refined_end_intervals: 2
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  foot_distance_margin_m: 0.0001
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
  lift_off_pitch_rate: true
  swing_pitch_rate: false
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
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 10
solve_time_s: 1.7412020479969215
dynamics_time_s: 0.44901893700443907
cost:
  total: 4276.272072371742
  torque: 4192.814548221011
  posture: 83.45752415073088
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9848469404865066e-06
    stance_foot_height_m: 1.1310848691201136e-06
    rod_closure_m: 1.0075273948473296e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.247097743670621e-06
    average_torso_yaw_rad: 2.2384028689118973e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.268506709756364e-11
    touchdown_foot_height_m: 2.1014301410104963e-12
    impact_velocity_xy_mps: 8.252981631429179e-13
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 6.938893903907228e-17
    unit_quaternion: 2.1760371282653068e-14
  worst_violation: 9.247097743670621e-06
  forward_simulation:
    pelvis_deviation_m: 7.626570739887063e-06
    swing_foot_deviation_m: 5.973440494642938e-05
    forward_sim_deviation_m: 5.973440494642938e-05
    integrator_steps: 100
  forward_sim_deviation_m: 5.973440494642938e-05
  periodicity_residual: 1.6950517288394362e-08
  dynamics_residual_N: 0.15622989166773316
initial_guess: warm-primal-dual
problem_key: 24b874cd0d645f2e
