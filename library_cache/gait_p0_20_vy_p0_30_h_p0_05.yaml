problem:
  speed_mps: 0.2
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
iterations: 7
solve_time_s: 4.010522659998969
dynamics_time_s: 1.0897560109951883
cost:
  total: 4424.443541060718
  torque: 4314.886962703116
  posture: 109.55657835760132
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.4776725101326456e-06
    stance_foot_height_m: 1.0230792925267074e-06
    rod_closure_m: 1.9461787736929637e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0663576649400333e-05
    average_torso_yaw_rad: 3.550650689481197e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0532948778721397e-10
    touchdown_foot_height_m: 9.650544252615134e-12
    impact_velocity_xy_mps: 7.846400612576687e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.643574579356937e-13
  worst_violation: 1.0663576649400333e-05
  forward_simulation:
    pelvis_deviation_m: 1.302200649502133e-05
    swing_foot_deviation_m: 0.00010526404510723166
    forward_sim_deviation_m: 0.00010526404510723166
    integrator_steps: 100
  forward_sim_deviation_m: 0.00010526404510723166
  periodicity_residual: 1.814746486417107e-08
  dynamics_residual_N: 0.24626942842377275
  pair:
    periodicity_a_to_b: 1.490929735226132e-08
    periodicity_b_to_a: 1.814746486417107e-08
    average_sagittal_velocity_mps: 0.20000000000000032
    average_lateral_velocity_mps: 0.3000000000000001
    average_sagittal_velocity_error_mps: 3.0531133177191805e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_30_h_p0_05
step_cost:
  total: 4592.484002809306
  torque: 4481.0239075928175
  posture: 111.46009521648814
problem_key: c5863318e4ca8f91
