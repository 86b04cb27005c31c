problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.3
  step_height_m: -0.1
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
iterations: 17
solve_time_s: 18.9635769000015
dynamics_time_s: 6.356996348018583
cost:
  total: 4693.274160527512
  torque: 4516.592567721179
  posture: 176.6815928063334
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.2069991259403574e-06
    stance_foot_height_m: 1.5155437052549736e-06
    rod_closure_m: 1.7340417990396872e-10
    friction_cone_N: 1.0190800725598941e-06
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0132892279135412e-05
    average_torso_yaw_rad: 4.657329297024469e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.859870487376408e-11
    touchdown_foot_height_m: 7.51557149847315e-12
    impact_velocity_xy_mps: 3.3236191576691e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.6201263381153694e-14
  worst_violation: 1.0132892279135412e-05
  forward_simulation:
    pelvis_deviation_m: 8.561799939996167e-06
    swing_foot_deviation_m: 6.272280421020013e-05
    forward_sim_deviation_m: 6.272280421020013e-05
    integrator_steps: 103
  forward_sim_deviation_m: 6.272280421020013e-05
  periodicity_residual: 3.7934618557500244e-08
  dynamics_residual_N: 0.4943498130317572
  pair:
    periodicity_a_to_b: 3.7934618557500244e-08
    periodicity_b_to_a: 2.0100449305004986e-08
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_30_h_m0_10
step_cost:
  total: 4782.045610042052
  torque: 4596.76223303512
  posture: 185.28337700693257
problem_key: d5cb67bd607b6945
