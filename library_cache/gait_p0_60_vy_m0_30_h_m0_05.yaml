problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.3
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
iterations: 11
solve_time_s: 8.082984458000283
dynamics_time_s: 2.0579286310166935
cost:
  total: 4260.636591071207
  torque: 4094.108525840796
  posture: 166.52806523041068
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.153378011822028e-06
    stance_foot_height_m: 7.985609556740436e-07
    rod_closure_m: 1.197690835397225e-10
    friction_cone_N: 8.128423752358123e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.920078532733075e-06
    average_torso_yaw_rad: 3.734352213395631e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.735703362838532e-11
    touchdown_foot_height_m: 6.927645956888995e-12
    impact_velocity_xy_mps: 6.426748022647644e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.9604318168831014e-12
  worst_violation: 9.920078532733075e-06
  forward_simulation:
    pelvis_deviation_m: 8.746327324354508e-06
    swing_foot_deviation_m: 5.7858358446812556e-05
    forward_sim_deviation_m: 5.7858358446812556e-05
    integrator_steps: 102
  forward_sim_deviation_m: 5.7858358446812556e-05
  periodicity_residual: 3.912461221666774e-08
  dynamics_residual_N: 0.4733803448785707
  pair:
    periodicity_a_to_b: 3.912461221666774e-08
    periodicity_b_to_a: 2.128726150907312e-08
    average_sagittal_velocity_mps: 0.5999999999999992
    average_lateral_velocity_mps: -0.3000000000000019
    average_sagittal_velocity_error_mps: 7.771561172376096e-16
    average_lateral_velocity_error_mps: 1.887379141862766e-15
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_30_h_m0_05
step_cost:
  total: 4345.076569132781
  torque: 4170.971236748201
  posture: 174.10533238457958
problem_key: 793bdf3279a24f14
