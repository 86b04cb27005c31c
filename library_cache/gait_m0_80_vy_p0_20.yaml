problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.2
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
iterations: 15
solve_time_s: 7.70424529400043
dynamics_time_s: 1.7006844649949926
cost:
  total: 3907.1966823155476
  torque: 3759.163174368856
  posture: 148.03350794669166
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7967748165703679e-07
    stance_foot_height_m: 1.4108518721356322e-07
    rod_closure_m: 4.75871564376007e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2417264331102924e-07
    average_torso_yaw_rad: 4.5583829267757843e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.401210240791712e-12
    touchdown_foot_height_m: 6.136896546493631e-13
    impact_velocity_xy_mps: 1.0729328883685163e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.661338147750939e-16
  worst_violation: 4.5583829267757843e-07
  forward_simulation:
    pelvis_deviation_m: 2.703739787043886e-07
    swing_foot_deviation_m: 2.706777103780009e-06
    forward_sim_deviation_m: 2.706777103780009e-06
    integrator_steps: 102
  forward_sim_deviation_m: 2.706777103780009e-06
  periodicity_residual: 4.292628086322026e-09
  dynamics_residual_N: 0.056444196211419495
  pair:
    periodicity_a_to_b: 4.025649508188067e-09
    periodicity_b_to_a: 4.292628086322026e-09
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.19999999999999998
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_20
step_cost:
  total: 3957.492377862476
  torque: 3806.1791127446522
  posture: 151.31326511782373
problem_key: 7db3dfd737a36b1d
