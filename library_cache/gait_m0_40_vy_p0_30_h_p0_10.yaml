problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.3
  step_height_m: 0.1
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
iterations: 18
solve_time_s: 9.291713334001543
dynamics_time_s: 2.617038652962947
cost:
  total: 4721.995936391104
  torque: 4609.914719649528
  posture: 112.08121674157606
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.384787895416746e-08
    stance_foot_height_m: 9.383286005137936e-08
    rod_closure_m: 1.3407641663576442e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.70027530343402e-08
    average_torso_yaw_rad: 3.263700975515466e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.189695573560903e-12
    touchdown_foot_height_m: 6.770695115676517e-13
    impact_velocity_xy_mps: 2.330034364235456e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.72635297355373e-14
  worst_violation: 3.263700975515466e-07
  forward_simulation:
    pelvis_deviation_m: 1.2799297398792167e-07
    swing_foot_deviation_m: 3.461674517810123e-06
    forward_sim_deviation_m: 3.461674517810123e-06
    integrator_steps: 115
  forward_sim_deviation_m: 3.461674517810123e-06
  periodicity_residual: 3.804251136330095e-09
  dynamics_residual_N: 0.07096245766103948
  pair:
    periodicity_a_to_b: 3.774416112989343e-09
    periodicity_b_to_a: 3.804251136330095e-09
    average_sagittal_velocity_mps: -0.40000000000000124
    average_lateral_velocity_mps: 0.2999999999999998
    average_sagittal_velocity_error_mps: 1.2212453270876722e-15
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_30_h_p0_10
step_cost:
  total: 4849.7040410029085
  torque: 4734.258072606035
  posture: 115.44596839687324
problem_key: d1a746399d79ae7f
