problem:
  speed_mps: -1.0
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
iterations: 14
solve_time_s: 3.5207463719998486
dynamics_time_s: 0.8523001829598797
cost:
  total: 4505.257201061445
  torque: 4356.344727621214
  posture: 148.91247344023117
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0334950201483792e-07
    stance_foot_height_m: 2.0335365247953208e-07
    rod_closure_m: 8.73814354207525e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4434562818166333e-07
    average_torso_yaw_rad: 2.1155989535746877e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.359679301571882e-11
    touchdown_foot_height_m: 5.1553830648920496e-12
    impact_velocity_xy_mps: 1.2076555033768699e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.81756864903582e-14
  worst_violation: 2.1155989535746877e-07
  forward_simulation:
    pelvis_deviation_m: 4.1564092064913803e-07
    swing_foot_deviation_m: 2.9636178143090666e-06
    forward_sim_deviation_m: 2.9636178143090666e-06
    integrator_steps: 104
  forward_sim_deviation_m: 2.9636178143090666e-06
  periodicity_residual: 4.195784719662754e-09
  dynamics_residual_N: 0.06150048536147068
  pair:
    periodicity_a_to_b: 3.946540094723616e-09
    periodicity_b_to_a: 4.195784719662754e-09
    average_sagittal_velocity_mps: -1.0000000000000002
    average_lateral_velocity_mps: 0.2000000000000002
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.942890293094024e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_20_h_p0_05
step_cost:
  total: 4563.750344615483
  torque: 4410.005924119644
  posture: 153.7444204958395
problem_key: b76396f19c60167a
