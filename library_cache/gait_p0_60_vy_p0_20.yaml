problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.2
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
iterations: 13
solve_time_s: 11.21669241899508
dynamics_time_s: 3.146313851037121
cost:
  total: 3894.7487707897317
  torque: 3754.2367948117108
  posture: 140.51197597802144
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4381016573843395e-06
    stance_foot_height_m: 6.473400975398613e-07
    rod_closure_m: 1.2404244298380718e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.11861602921011e-06
    average_torso_yaw_rad: 4.6190040886746886e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3368116688391354e-11
    touchdown_foot_height_m: 1.888197931343427e-12
    impact_velocity_xy_mps: 4.888756066634414e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.2440716779547074e-13
  worst_violation: 9.11861602921011e-06
  forward_simulation:
    pelvis_deviation_m: 6.589696118005828e-06
    swing_foot_deviation_m: 3.425656289413217e-05
    forward_sim_deviation_m: 3.425656289413217e-05
    integrator_steps: 101
  forward_sim_deviation_m: 3.425656289413217e-05
  periodicity_residual: 3.3904838936393844e-08
  dynamics_residual_N: 0.41757843441390463
  pair:
    periodicity_a_to_b: 2.232592555273527e-08
    periodicity_b_to_a: 3.3904838936393844e-08
    average_sagittal_velocity_mps: 0.6000000000000002
    average_lateral_velocity_mps: 0.19999999999999982
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.942890293094024e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_20
step_cost:
  total: 3902.18091573138
  torque: 3765.172240920894
  posture: 137.008674810486
problem_key: db63570a78e04d6b
