problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.2
  step_height_m: 0.1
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
iterations: 13
solve_time_s: 3.2682659850033815
dynamics_time_s: 0.9899775190933724
cost:
  total: 4912.1563396800575
  torque: 4751.676121974465
  posture: 160.4802177055924
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4900159567992075e-06
    stance_foot_height_m: 2.137293085041625e-06
    rod_closure_m: 2.964254397497257e-10
    friction_cone_N: 3.0047935216921196e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1932360929190634e-05
    average_torso_yaw_rad: 5.869389406410689e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.182692191899293e-11
    touchdown_foot_height_m: 7.272640822897358e-12
    impact_velocity_xy_mps: 1.202438149050522e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0607070777268746e-12
  worst_violation: 1.1932360929190634e-05
  forward_simulation:
    pelvis_deviation_m: 1.4458784136494129e-05
    swing_foot_deviation_m: 0.00010081634452005165
    forward_sim_deviation_m: 0.00010081634452005165
    integrator_steps: 102
  forward_sim_deviation_m: 0.00010081634452005165
  periodicity_residual: 2.182588332289015e-08
  dynamics_residual_N: 0.6578451142701596
  pair:
    periodicity_a_to_b: 2.182588332289015e-08
    periodicity_b_to_a: 1.8361055786897396e-08
    average_sagittal_velocity_mps: 0.8000000000000007
    average_lateral_velocity_mps: -0.19999999999999843
    average_sagittal_velocity_error_mps: 6.661338147750939e-16
    average_lateral_velocity_error_mps: 1.582067810090848e-15
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_20_h_p0_10
step_cost:
  total: 4891.43942490856
  torque: 4726.833002530565
  posture: 164.60642237799536
problem_key: c777e54ccbfea0dc
