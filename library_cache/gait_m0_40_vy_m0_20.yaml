problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.2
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
    stance_foot_drift_m: 1.8764179382929624e-06
    stance_foot_height_m: 5.031907875790997e-07
    rod_closure_m: 1.1525391752087444e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.451110051564175e-06
    average_torso_yaw_rad: 2.4576271921619014e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.0782712170560203e-10
    touchdown_foot_height_m: 1.8288134895350083e-11
    impact_velocity_xy_mps: 7.743473397214817e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.5701663020072374e-12
  worst_violation: 7.451110051564175e-06
  forward_simulation:
    pelvis_deviation_m: 1.1254340701360214e-05
    swing_foot_deviation_m: 0.00010105103605813856
    forward_sim_deviation_m: 0.00010105103605813856
    integrator_steps: 100
  forward_sim_deviation_m: 0.00010105103605813856
  periodicity_residual: 1.4054308694610995e-07
  dynamics_residual_N: 0.20481870148724823
  pair:
    periodicity_a_to_b: 5.1864516681376926e-08
    periodicity_b_to_a: 1.4054308694610995e-07
    average_sagittal_velocity_mps: -0.39999999999999936
    average_lateral_velocity_mps: -0.1999999999999994
    average_sagittal_velocity_error_mps: 6.661338147750939e-16
    average_lateral_velocity_error_mps: 6.106226635438361e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_20
step_cost:
  total: 3730.7365329183353
  torque: 3640.94363602272
  posture: 89.79289689561544
problem_key: 7c4ba233f61263a2
