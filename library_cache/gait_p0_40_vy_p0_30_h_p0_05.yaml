problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.3
  step_height_m: 0.05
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
solve_time_s: 8.638591775998066
dynamics_time_s: 2.5244336830146494
cost:
  total: 4368.486374008175
  torque: 4260.220724819757
  posture: 108.26564918841652
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.618268648059031e-06
    stance_foot_height_m: 8.480747709371794e-07
    rod_closure_m: 1.8485879493823631e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.262917257764422e-06
    average_torso_yaw_rad: 3.8697436751311196e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2333165205620357e-14
    touchdown_foot_height_m: 2.944103294488798e-13
    impact_velocity_xy_mps: 1.924212742268616e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.687538997430238e-14
  worst_violation: 9.262917257764422e-06
  forward_simulation:
    pelvis_deviation_m: 8.293342184945704e-06
    swing_foot_deviation_m: 4.988655781696431e-05
    forward_sim_deviation_m: 4.988655781696431e-05
    integrator_steps: 101
  forward_sim_deviation_m: 4.988655781696431e-05
  periodicity_residual: 2.348591432443925e-08
  dynamics_residual_N: 0.31001495192026596
  pair:
    periodicity_a_to_b: 1.607522204238876e-08
    periodicity_b_to_a: 2.348591432443925e-08
    average_sagittal_velocity_mps: 0.40000000000000036
    average_lateral_velocity_mps: 0.2999999999999999
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_30_h_p0_05
step_cost:
  total: 4481.118694705198
  torque: 4372.123151442183
  posture: 108.99554326301464
problem_key: f7b2889fcd9a9852
