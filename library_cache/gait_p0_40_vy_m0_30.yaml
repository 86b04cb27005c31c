problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.3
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
solve_time_s: 14.10233673699986
dynamics_time_s: 4.525985674023104
cost:
  total: 3928.4708835706706
  torque: 3829.5319578710723
  posture: 98.93892569959827
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.296947759011016e-06
    stance_foot_height_m: 6.547571390902451e-07
    rod_closure_m: 1.57144408596821e-10
    friction_cone_N: 3.121402144146293e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.727643793306085e-06
    average_torso_yaw_rad: 3.2403484294873594e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.2249670994718484e-12
    touchdown_foot_height_m: 8.209960489224954e-13
    impact_velocity_xy_mps: 8.853741958331218e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.061728813871014e-12
  worst_violation: 9.727643793306085e-06
  forward_simulation:
    pelvis_deviation_m: 1.1738809081284504e-05
    swing_foot_deviation_m: 6.833793778460628e-05
    forward_sim_deviation_m: 6.833793778460628e-05
    integrator_steps: 99
  forward_sim_deviation_m: 6.833793778460628e-05
  periodicity_residual: 4.9054089013012e-08
  dynamics_residual_N: 0.44719977697377544
  pair:
    periodicity_a_to_b: 4.9054089013012e-08
    periodicity_b_to_a: 1.781854330751287e-08
    average_sagittal_velocity_mps: 0.40000000000000047
    average_lateral_velocity_mps: -0.29999999999999916
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-16
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_30
step_cost:
  total: 3913.329748382688
  torque: 3813.612419136951
  posture: 99.71732924573739
problem_key: e434a2a377511f24
