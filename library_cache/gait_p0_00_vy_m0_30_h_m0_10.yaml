problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.3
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
iterations: 10
solve_time_s: 5.193509058000927
dynamics_time_s: 1.2910998949882924
cost:
  total: 4587.7870800149885
  torque: 4466.679623387951
  posture: 121.10745662703746
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0873888317552982e-07
    stance_foot_height_m: 8.159839816335168e-08
    rod_closure_m: 6.014511111374077e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.784684726634026e-08
    average_torso_yaw_rad: 2.977374004243735e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.6262129709853665e-10
    touchdown_foot_height_m: 1.4848705598424772e-11
    impact_velocity_xy_mps: 1.3448517473257926e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1324274851176597e-14
  worst_violation: 2.977374004243735e-07
  forward_simulation:
    pelvis_deviation_m: 1.9021315749046873e-07
    swing_foot_deviation_m: 1.1780755254229941e-06
    forward_sim_deviation_m: 1.1780755254229941e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.1780755254229941e-06
  periodicity_residual: 4.21366085773256e-09
  dynamics_residual_N: 0.03677512507942993
  pair:
    periodicity_a_to_b: 4.21366085773256e-09
    periodicity_b_to_a: 3.983468027657366e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_30_h_m0_10
step_cost:
  total: 4754.213523716748
  torque: 4630.9129882725465
  posture: 123.30053544420109
problem_key: fd1d8eb539f54e6f
