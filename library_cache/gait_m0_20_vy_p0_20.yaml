problem:
  speed_mps: -0.2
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
iterations: 12
solve_time_s: 10.517572976998053
dynamics_time_s: 3.1761032060239813
cost:
  total: 3825.1821531987907
  torque: 3753.4013508325347
  posture: 71.78080236625615
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7786353811027888e-06
    stance_foot_height_m: 3.118317258576919e-07
    rod_closure_m: 1.2539647098464002e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.409766227680538e-06
    average_torso_yaw_rad: 2.6982607019916313e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.398447876584684e-12
    touchdown_foot_height_m: 9.531611611102164e-13
    impact_velocity_xy_mps: 1.3370780177490715e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.8833827526759706e-15
  worst_violation: 8.409766227680538e-06
  forward_simulation:
    pelvis_deviation_m: 1.155044104398144e-05
    swing_foot_deviation_m: 9.318246417820636e-05
    forward_sim_deviation_m: 9.318246417820636e-05
    integrator_steps: 99
  forward_sim_deviation_m: 9.318246417820636e-05
  periodicity_residual: 1.7395595686142684e-08
  dynamics_residual_N: 0.19845895459676477
  pair:
    periodicity_a_to_b: 1.6236802014013563e-08
    periodicity_b_to_a: 1.7395595686142684e-08
    average_sagittal_velocity_mps: -0.20000000000000004
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_20
step_cost:
  total: 3841.9236568651754
  torque: 3771.0775313302597
  posture: 70.8461255349157
problem_key: b396f97cb347e1d2
