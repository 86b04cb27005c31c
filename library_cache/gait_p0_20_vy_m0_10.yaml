problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.1
  step_height_m: 0.0
  step_time_s: 0.4
  num_knots: 11
  refined_end_intervals: 2
  collocation: lobatto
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
    cold_start: auto
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    banded_stage_mu_init: 1.0e-07
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 16
solve_time_s: 3.6160530659981305
dynamics_time_s: 0.8542505020377575
cost:
  total: 3758.043299658792
  torque: 3691.19149078978
  posture: 66.85180886901193
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.21205924564261e-08
    stance_foot_height_m: 4.107457747537513e-08
    rod_closure_m: 3.2705615993222636e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 5.558613407519277e-08
    average_torso_yaw_rad: 2.757661633951986e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.804326597152419e-12
    touchdown_foot_height_m: 8.354289482426225e-13
    impact_velocity_xy_mps: 1.4059642772928926e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.633893517322576e-13
  worst_violation: 2.757661633951986e-07
  forward_simulation:
    pelvis_deviation_m: 9.729335821509126e-08
    swing_foot_deviation_m: 1.572352982990464e-06
    forward_sim_deviation_m: 1.572352982990464e-06
    integrator_steps: 108
  forward_sim_deviation_m: 1.572352982990464e-06
  periodicity_residual: 4.387936014538241e-09
  dynamics_residual_N: 0.028681778169559635
  pair:
    periodicity_a_to_b: 4.387936014538241e-09
    periodicity_b_to_a: 4.332677105978178e-09
    average_sagittal_velocity_mps: 0.1999999999999995
    average_lateral_velocity_mps: -0.09999999999999978
    average_sagittal_velocity_error_mps: 4.996003610813204e-16
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_p0_10
step_cost:
  total: 3755.488866784374
  torque: 3688.496595465425
  posture: 66.99227131894875
problem_key: c50a43ad2bbb02d3
