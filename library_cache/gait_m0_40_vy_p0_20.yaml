problem:
  speed_mps: -0.4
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
iterations: 14
solve_time_s: 11.293102242001623
dynamics_time_s: 3.2969282459671376
cost:
  total: 3765.025668426519
  torque: 3673.969949417484
  posture: 91.05571900903513
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.889774514873821e-06
    stance_foot_height_m: 3.606277753157028e-07
    rod_closure_m: 1.4581058582763262e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.183473067864682e-06
    average_torso_yaw_rad: 2.4290770117807144e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4860031834232524e-11
    touchdown_foot_height_m: 1.4506451595508452e-12
    impact_velocity_xy_mps: 4.177644341574194e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.417710972707937e-13
  worst_violation: 9.183473067864682e-06
  forward_simulation:
    pelvis_deviation_m: 9.764794804589909e-06
    swing_foot_deviation_m: 9.887339378919898e-05
    forward_sim_deviation_m: 9.887339378919898e-05
    integrator_steps: 101
  forward_sim_deviation_m: 9.887339378919898e-05
  periodicity_residual: 1.4054308694610995e-07
  dynamics_residual_N: 0.2020599412615951
  pair:
    periodicity_a_to_b: 1.4054308694610995e-07
    periodicity_b_to_a: 5.1864516681376926e-08
    average_sagittal_velocity_mps: -0.39999999999999936
    average_lateral_velocity_mps: 0.1999999999999994
    average_sagittal_velocity_error_mps: 6.661338147750939e-16
    average_lateral_velocity_error_mps: 6.106226635438361e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_20
step_cost:
  total: 3799.314803934703
  torque: 3706.996262812248
  posture: 92.3185411224548
problem_key: f477bc3b5a57917f
