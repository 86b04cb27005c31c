problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.2
  step_height_m: -0.05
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
iterations: 16
solve_time_s: 8.812854048999725
dynamics_time_s: 2.24829581699305
cost:
  total: 4158.590811080021
  torque: 4005.433755912535
  posture: 153.1570551674862
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7028618325143352e-07
    stance_foot_height_m: 1.7028620613590562e-07
    rod_closure_m: 7.06704694763971e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4415246491489643e-07
    average_torso_yaw_rad: 4.797103403094208e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.5541587296800868e-14
    touchdown_foot_height_m: 2.274916366395985e-13
    impact_velocity_xy_mps: 7.703317150831168e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-16
  worst_violation: 4.797103403094208e-07
  forward_simulation:
    pelvis_deviation_m: 2.1569005570179883e-07
    swing_foot_deviation_m: 2.175814228927712e-06
    forward_sim_deviation_m: 2.175814228927712e-06
    integrator_steps: 99
  forward_sim_deviation_m: 2.175814228927712e-06
  periodicity_residual: 4.007490977953054e-09
  dynamics_residual_N: 0.05934381352608398
  pair:
    periodicity_a_to_b: 3.742204324197473e-09
    periodicity_b_to_a: 4.007490977953054e-09
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.19999999999999996
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_20_h_m0_05
step_cost:
  total: 4132.711775658631
  torque: 3978.686693184443
  posture: 154.0250824741886
problem_key: 0905f66c6c71efac
