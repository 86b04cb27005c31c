problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.2
  step_height_m: 0.05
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
iterations: 17
solve_time_s: 6.886144738004077
dynamics_time_s: 1.6364523719748831
cost:
  total: 4327.917219953614
  torque: 4177.113074298059
  posture: 150.8041456555548
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7547240749316018e-07
    stance_foot_height_m: 1.754741034559748e-07
    rod_closure_m: 1.219726541989985e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1360941051921208e-07
    average_torso_yaw_rad: 3.998886961441208e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.3628182910387346e-12
    touchdown_foot_height_m: 2.255078068724714e-12
    impact_velocity_xy_mps: 6.579581324217543e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.083400284571326e-13
  worst_violation: 3.998886961441208e-07
  forward_simulation:
    pelvis_deviation_m: 1.1268209650407023e-06
    swing_foot_deviation_m: 2.5486268603093645e-05
    forward_sim_deviation_m: 2.5486268603093645e-05
    integrator_steps: 103
  forward_sim_deviation_m: 2.5486268603093645e-05
  periodicity_residual: 4.109208529001762e-09
  dynamics_residual_N: 0.23028281114374494
  pair:
    periodicity_a_to_b: 4.109208529001762e-09
    periodicity_b_to_a: 3.963732009282239e-09
    average_sagittal_velocity_mps: 0.6000000000000005
    average_lateral_velocity_mps: 0.19999999999999776
    average_sagittal_velocity_error_mps: 5.551115123125783e-16
    average_lateral_velocity_error_mps: 2.248201624865942e-15
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_20_h_p0_05
step_cost:
  total: 4350.435456973857
  torque: 4202.968319846107
  posture: 147.46713712774968
problem_key: 3ece086e30284289
