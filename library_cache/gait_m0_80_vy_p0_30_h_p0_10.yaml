problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.3
  step_height_m: 0.1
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
iterations: 18
solve_time_s: 4.5150910270021996
dynamics_time_s: 1.0963608009260497
cost:
  total: 4824.690508512782
  torque: 4652.769031575327
  posture: 171.92147693745494
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7087414766470133e-07
    stance_foot_height_m: 1.141819706146352e-07
    rod_closure_m: 1.5910950335040752e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0895586309596249e-07
    average_torso_yaw_rad: 4.3529859401335736e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.0313916625773398e-13
    touchdown_foot_height_m: 3.111400026512001e-14
    impact_velocity_xy_mps: 8.663434553080052e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.8833827526759706e-15
  worst_violation: 4.3529859401335736e-07
  forward_simulation:
    pelvis_deviation_m: 4.298559165117794e-07
    swing_foot_deviation_m: 4.305892121108184e-06
    forward_sim_deviation_m: 4.305892121108184e-06
    integrator_steps: 109
  forward_sim_deviation_m: 4.305892121108184e-06
  periodicity_residual: 3.815101123905151e-09
  dynamics_residual_N: 0.07011825374885561
  pair:
    periodicity_a_to_b: 3.5741899440111524e-09
    periodicity_b_to_a: 3.815101123905151e-09
    average_sagittal_velocity_mps: -0.8000000000000004
    average_lateral_velocity_mps: 0.29999999999999993
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_30_h_p0_10
step_cost:
  total: 4912.224855430912
  torque: 4732.387650816857
  posture: 179.8372046140552
problem_key: a3e05cc127934707
