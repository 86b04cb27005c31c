problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.1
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
iterations: 10
solve_time_s: 9.394965876999777
dynamics_time_s: 2.6836488669578102
cost:
  total: 4784.471649114745
  torque: 4642.785115562662
  posture: 141.6865335520817
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.6678845422151154e-06
    stance_foot_height_m: 1.7433238582303945e-06
    rod_closure_m: 1.84576909312284e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0620607626593013e-05
    average_torso_yaw_rad: 5.233778585436027e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.6132600530334973e-10
    touchdown_foot_height_m: 2.2883112071880873e-11
    impact_velocity_xy_mps: 3.941491577563738e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.4177325979858324e-11
  worst_violation: 1.0620607626593013e-05
  forward_simulation:
    pelvis_deviation_m: 5.843996593473347e-06
    swing_foot_deviation_m: 2.6206027538000983e-05
    forward_sim_deviation_m: 2.6206027538000983e-05
    integrator_steps: 102
  forward_sim_deviation_m: 2.6206027538000983e-05
  periodicity_residual: 3.0293536124048615e-08
  dynamics_residual_N: 0.5890585384022184
  pair:
    periodicity_a_to_b: 2.5046878349144208e-08
    periodicity_b_to_a: 3.0293536124048615e-08
    average_sagittal_velocity_mps: 0.9999999999999983
    average_lateral_velocity_mps: 0.10000000000000187
    average_sagittal_velocity_error_mps: 1.6653345369377348e-15
    average_lateral_velocity_error_mps: 1.8596235662471372e-15
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_m0_10_h_m0_10
step_cost:
  total: 4753.712801289885
  torque: 4614.976412900937
  posture: 138.73638838894718
problem_key: a58d6c710e363b73
