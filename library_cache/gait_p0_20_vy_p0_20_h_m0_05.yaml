problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.2
  step_height_m: -0.05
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
iterations: 8
solve_time_s: 2.4131982710023294
dynamics_time_s: 0.6933905099940603
cost:
  total: 4161.366007109206
  torque: 4079.7007975518836
  posture: 81.6652095573228
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.585318917114332e-06
    stance_foot_height_m: 9.059503307332073e-07
    rod_closure_m: 9.739309358991477e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.3839309916818454e-06
    average_torso_yaw_rad: 2.2995553410157807e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.7904005974600874e-10
    touchdown_foot_height_m: 3.54667337165715e-11
    impact_velocity_xy_mps: 2.977744439913721e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.394795721258561e-12
  worst_violation: 7.3839309916818454e-06
  forward_simulation:
    pelvis_deviation_m: 7.281250897520875e-06
    swing_foot_deviation_m: 5.703963355742703e-05
    forward_sim_deviation_m: 5.703963355742703e-05
    integrator_steps: 100
  forward_sim_deviation_m: 5.703963355742703e-05
  periodicity_residual: 2.0384609000778653e-08
  dynamics_residual_N: 0.20852778984383136
  pair:
    periodicity_a_to_b: 1.5676429931943403e-08
    periodicity_b_to_a: 2.0384609000778653e-08
    average_sagittal_velocity_mps: 0.20000000000000118
    average_lateral_velocity_mps: 0.19999999999999982
    average_sagittal_velocity_error_mps: 1.1657341758564144e-15
    average_lateral_velocity_error_mps: 1.942890293094024e-16
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_20_h_m0_05
step_cost:
  total: 4075.6995366082074
  torque: 3995.7372280091804
  posture: 79.96230859902683
problem_key: 41e13ee99937562c
