problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.3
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
iterations: 10
solve_time_s: 4.797467994998442
dynamics_time_s: 1.2486320730022271
cost:
  total: 4294.207458788848
  torque: 4179.021508901238
  posture: 115.18594988761046
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0356504828723523e-07
    stance_foot_height_m: 5.522787720896316e-08
    rod_closure_m: 3.8937963964258415e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 5.896395572387788e-08
    average_torso_yaw_rad: 2.868468334971011e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.560369075127175e-10
    touchdown_foot_height_m: 2.3675894578190082e-11
    impact_velocity_xy_mps: 1.2711428697825822e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.217248937900877e-15
  worst_violation: 2.868468334971011e-07
  forward_simulation:
    pelvis_deviation_m: 1.6342395797866528e-07
    swing_foot_deviation_m: 1.2325222838786579e-06
    forward_sim_deviation_m: 1.2325222838786579e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.2325222838786579e-06
  periodicity_residual: 4.256953678449804e-09
  dynamics_residual_N: 0.030250359898445822
  pair:
    periodicity_a_to_b: 4.256953678449804e-09
    periodicity_b_to_a: 4.043940238229737e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_30_h_m0_05
step_cost:
  total: 4463.83844752412
  torque: 4346.728920766918
  posture: 117.10952675720176
problem_key: 6b48471debea8787
