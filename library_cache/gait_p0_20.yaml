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
iterations: 11
solve_time_s: 1.2938706900022225
dynamics_time_s: 0.36327029798849253
cost:
  total: 3707.2183084168196
  torque: 3626.5487539070014
  posture: 80.66955450981821
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0912868445993604e-06
    stance_foot_height_m: 3.411497114108597e-07
    rod_closure_m: 1.3313627977851183e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.119740927461383e-06
    average_torso_yaw_rad: 2.5813961392821654e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.4180403702139265e-10
    touchdown_foot_height_m: 2.7106768218931876e-11
    impact_velocity_xy_mps: 3.302623174938901e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 4.690692279041286e-15
    unit_quaternion: 1.9403145756768936e-11
  worst_violation: 9.119740927461383e-06
  forward_simulation:
    pelvis_deviation_m: 9.054662913551636e-06
    swing_foot_deviation_m: 4.804726301851729e-05
    forward_sim_deviation_m: 4.804726301851729e-05
    integrator_steps: 101
  forward_sim_deviation_m: 4.804726301851729e-05
  periodicity_residual: 1.9656035687987128e-08
  dynamics_residual_N: 0.29366620806079347
initial_guess: warm-primal-dual
problem_key: f87bc6820a23c55d
