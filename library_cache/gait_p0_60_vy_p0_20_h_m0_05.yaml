problem:
  speed_mps: 0.6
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
iterations: 12
solve_time_s: 5.462989747997199
dynamics_time_s: 1.5705932070486597
cost:
  total: 4206.913578592439
  torque: 4059.9168349647302
  posture: 146.99674362770884
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.5380201213870413e-06
    stance_foot_height_m: 7.809262787608628e-07
    rod_closure_m: 1.1767153917929818e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.546802684744474e-06
    average_torso_yaw_rad: 4.230038337931386e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.5022617427156005e-11
    touchdown_foot_height_m: 4.682275400735847e-12
    impact_velocity_xy_mps: 5.211345244227061e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.595524044110789e-14
  worst_violation: 9.546802684744474e-06
  forward_simulation:
    pelvis_deviation_m: 4.820935506332211e-06
    swing_foot_deviation_m: 3.2453597543500814e-05
    forward_sim_deviation_m: 3.2453597543500814e-05
    integrator_steps: 100
  forward_sim_deviation_m: 3.2453597543500814e-05
  periodicity_residual: 2.8893115011641157e-08
  dynamics_residual_N: 0.39562531036009574
  pair:
    periodicity_a_to_b: 2.1157764873436236e-08
    periodicity_b_to_a: 2.8893115011641157e-08
    average_sagittal_velocity_mps: 0.6
    average_lateral_velocity_mps: 0.20000000000000023
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_20_h_m0_05
step_cost:
  total: 4147.652247938621
  torque: 4005.840746601658
  posture: 141.811501336963
problem_key: ee1080be718186c9
