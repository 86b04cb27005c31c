problem:
  speed_mps: 0.2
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
iterations: 12
solve_time_s: 1.8183135540020885
dynamics_time_s: 0.5781990400137147
cost:
  total: 3707.079531097497
  torque: 3626.3744349122394
  posture: 80.7050961852572
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0552557150332884e-06
    stance_foot_height_m: 3.3610675593404027e-07
    rod_closure_m: 1.2194445453417302e-10
    friction_cone_N: 1.3342867025985624e-05
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.485131097071268e-06
    average_torso_yaw_rad: 2.5145859291862563e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.6862100178030063e-10
    touchdown_foot_height_m: 3.496081202314372e-11
    impact_velocity_xy_mps: 2.118293387920467e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.7755575615628914e-17
    unit_quaternion: 9.026113190202523e-13
  worst_violation: 1.3342867025985624e-05
  forward_simulation:
    pelvis_deviation_m: 8.921063153336576e-06
    swing_foot_deviation_m: 4.535941476167598e-05
    forward_sim_deviation_m: 4.535941476167598e-05
    integrator_steps: 100
  forward_sim_deviation_m: 4.535941476167598e-05
  periodicity_residual: 2.1808982954008016e-06
  dynamics_residual_N: 0.29098856944204776
initial_guess: warm-primal-dual
problem_key: a863950227412ac6
