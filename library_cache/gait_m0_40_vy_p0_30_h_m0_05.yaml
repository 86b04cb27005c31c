problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.3
  step_height_m: -0.05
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
iterations: 15
solve_time_s: 8.00487178700132
dynamics_time_s: 2.354188431003422
cost:
  total: 4149.003123195841
  torque: 4042.541945553722
  posture: 106.46117764211878
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.8424881039202923e-06
    stance_foot_height_m: 1.0072274674380322e-06
    rod_closure_m: 1.0232692471134897e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.8494454157206e-06
    average_torso_yaw_rad: 2.8300342445257247e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.72653173245596e-11
    touchdown_foot_height_m: 1.842359598214216e-12
    impact_velocity_xy_mps: 2.1638524305700457e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.2959412149248237e-13
  worst_violation: 7.8494454157206e-06
  forward_simulation:
    pelvis_deviation_m: 8.428832461326712e-06
    swing_foot_deviation_m: 9.131655994847377e-05
    forward_sim_deviation_m: 9.131655994847377e-05
    integrator_steps: 101
  forward_sim_deviation_m: 9.131655994847377e-05
  periodicity_residual: 3.9227374348804744e-08
  dynamics_residual_N: 0.1538098269377457
  pair:
    periodicity_a_to_b: 2.2028403767748728e-08
    periodicity_b_to_a: 3.9227374348804744e-08
    average_sagittal_velocity_mps: -0.40000000000000013
    average_lateral_velocity_mps: 0.30000000000000027
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_30_h_m0_05
step_cost:
  total: 4038.853889063101
  torque: 3935.174145340925
  posture: 103.67974372217613
problem_key: 4ba28675aafbfba6
