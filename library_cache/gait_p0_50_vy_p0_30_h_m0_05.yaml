problem:
  speed_mps: 0.5
  lateral_speed_mps: 0.3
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
iterations: 28
solve_time_s: 6.172153065002931
dynamics_time_s: 1.4144170179934008
cost:
  total: 4202.368118716249
  torque: 4039.435721022118
  posture: 162.93239769413123
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7027181918594092e-07
    stance_foot_height_m: 1.0963393712315472e-07
    rod_closure_m: 8.799194706199387e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.0842966676688007e-07
    average_torso_yaw_rad: 1.894023915656462e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.7675812803887319e-12
    touchdown_foot_height_m: 1.9032692089027137e-13
    impact_velocity_xy_mps: 1.2088017869657519e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.5757174171303632e-14
  worst_violation: 2.0842966676688007e-07
  forward_simulation:
    pelvis_deviation_m: 8.319522153330219e-07
    swing_foot_deviation_m: 1.8048342620720343e-05
    forward_sim_deviation_m: 1.8048342620720343e-05
    integrator_steps: 104
  forward_sim_deviation_m: 1.8048342620720343e-05
  periodicity_residual: 4.404466791285699e-09
  dynamics_residual_N: 0.22209899954965096
  pair:
    periodicity_a_to_b: 4.326862645953611e-09
    periodicity_b_to_a: 4.404466791285699e-09
    average_sagittal_velocity_mps: 0.49999999999999883
    average_lateral_velocity_mps: 0.30000000000000027
    average_sagittal_velocity_error_mps: 1.1657341758564144e-15
    average_lateral_velocity_error_mps: 2.7755575615628914e-16
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_m0_30_h_m0_05
step_cost:
  total: 4124.282086478104
  torque: 3969.441661949419
  posture: 154.8404245286853
problem_key: aaa37aca528ba242
