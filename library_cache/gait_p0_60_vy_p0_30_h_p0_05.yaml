problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.3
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
solve_time_s: 4.5278801239983295
dynamics_time_s: 1.1461173989955569
cost:
  total: 4383.908078245042
  torque: 4214.269252129606
  posture: 169.63882611543664
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9497989113548275e-07
    stance_foot_height_m: 1.949801710782184e-07
    rod_closure_m: 1.4944490089874307e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.0183009760639783e-07
    average_torso_yaw_rad: 3.677138149245189e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.736196689446756e-12
    touchdown_foot_height_m: 8.804068585277491e-13
    impact_velocity_xy_mps: 1.7532566978090136e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.0028423364237824e-13
  worst_violation: 3.677138149245189e-07
  forward_simulation:
    pelvis_deviation_m: 1.52365968121648e-06
    swing_foot_deviation_m: 3.828949595120306e-05
    forward_sim_deviation_m: 3.828949595120306e-05
    integrator_steps: 103
  forward_sim_deviation_m: 3.828949595120306e-05
  periodicity_residual: 4.0395513600799404e-09
  dynamics_residual_N: 0.25823362412317863
  pair:
    periodicity_a_to_b: 4.0395513600799404e-09
    periodicity_b_to_a: 3.8804475188669585e-09
    average_sagittal_velocity_mps: 0.5999999999999989
    average_lateral_velocity_mps: 0.30000000000000027
    average_sagittal_velocity_error_mps: 1.1102230246251565e-15
    average_lateral_velocity_error_mps: 2.7755575615628914e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_30_h_p0_05
step_cost:
  total: 4432.071388965346
  torque: 4265.799682728657
  posture: 166.27170623668886
problem_key: 81a698bf43466814
