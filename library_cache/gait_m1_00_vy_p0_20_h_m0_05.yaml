problem:
  speed_mps: -1.0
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
iterations: 41
solve_time_s: 12.66398886800016
dynamics_time_s: 3.8869744339826866
cost:
  total: 4308.416808743104
  torque: 4153.247515013633
  posture: 155.16929372947118
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.439956196130134e-06
    stance_foot_height_m: 2.465689565252227e-06
    rod_closure_m: 1.4648127155680868e-10
    friction_cone_N: 2.8222582633687337e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2883079189837329e-05
    average_torso_yaw_rad: 2.6822152968076704e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0168905569374595e-10
    touchdown_foot_height_m: 9.72642105745436e-12
    impact_velocity_xy_mps: 1.8534011131388084e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.481304630298837e-14
  worst_violation: 1.2883079189837329e-05
  forward_simulation:
    pelvis_deviation_m: 1.5808485868133417e-05
    swing_foot_deviation_m: 0.0002129857229734972
    forward_sim_deviation_m: 0.0002129857229734972
    integrator_steps: 100
  forward_sim_deviation_m: 0.0002129857229734972
  periodicity_residual: 1.9146923628809986e-06
  dynamics_residual_N: 0.38266630837457427
  pair:
    periodicity_a_to_b: 1.9146923628809986e-06
    periodicity_b_to_a: 2.7464463425719288e-08
    average_sagittal_velocity_mps: -0.9999999999999999
    average_lateral_velocity_mps: 0.1999999999999999
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_20_h_m0_05
step_cost:
  total: 4280.99124758349
  torque: 4125.592066751774
  posture: 155.39918083171628
problem_key: 3e812737cd6cd693
