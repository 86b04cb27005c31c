problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.2
  step_height_m: -0.1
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
solve_time_s: 11.49653848199523
dynamics_time_s: 2.8380743490488385
cost:
  total: 4426.4141004597695
  torque: 4265.270565208675
  posture: 161.1435352510943
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5032815299520497e-07
    stance_foot_height_m: 1.4799442304286314e-07
    rod_closure_m: 9.048417570767242e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4688291164031466e-07
    average_torso_yaw_rad: 4.4791751181694726e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2979263924779306e-12
    touchdown_foot_height_m: 3.3353875217301265e-13
    impact_velocity_xy_mps: 1.109443266422705e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.661338147750939e-16
  worst_violation: 4.4791751181694726e-07
  forward_simulation:
    pelvis_deviation_m: 1.8082877369852455e-07
    swing_foot_deviation_m: 2.320872393066208e-06
    forward_sim_deviation_m: 2.320872393066208e-06
    integrator_steps: 101
  forward_sim_deviation_m: 2.320872393066208e-06
  periodicity_residual: 4.024672151103914e-09
  dynamics_residual_N: 0.07093971713612746
  pair:
    periodicity_a_to_b: 3.743010679180259e-09
    periodicity_b_to_a: 4.024672151103914e-09
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.19999999999999996
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_20_h_m0_10
step_cost:
  total: 4401.2554409538125
  torque: 4239.282757121735
  posture: 161.97268383207737
problem_key: f40a6f41e9b93f11
