problem:
  speed_mps: 1.0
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
iterations: 12
solve_time_s: 2.887378835999698
dynamics_time_s: 0.6729559130035341
cost:
  total: 4847.776721586819
  torque: 4665.561910243459
  posture: 182.2148113433597
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6984141124054553e-07
    stance_foot_height_m: 1.1813706305568994e-07
    rod_closure_m: 1.1274925437732009e-10
    friction_cone_N: 2.2410547894033772e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1743700977851696e-07
    average_torso_yaw_rad: 4.3583801256712705e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.6817663211999474e-11
    touchdown_foot_height_m: 2.855549130487134e-12
    impact_velocity_xy_mps: 1.0251561752272487e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.800781745942004e-13
  worst_violation: 4.3583801256712705e-07
  forward_simulation:
    pelvis_deviation_m: 4.5339566700601264e-07
    swing_foot_deviation_m: 3.6991964006784587e-06
    forward_sim_deviation_m: 3.6991964006784587e-06
    integrator_steps: 108
  forward_sim_deviation_m: 3.6991964006784587e-06
  periodicity_residual: 4.54602533395132e-09
  dynamics_residual_N: 0.1615218595496941
  pair:
    periodicity_a_to_b: 4.51765069797716e-09
    periodicity_b_to_a: 4.54602533395132e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: -0.3000000000000001
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_30_h_m0_10
step_cost:
  total: 4936.164255327169
  torque: 4746.107192630241
  posture: 190.0570626969276
problem_key: dcd0bde56cb9e05c
