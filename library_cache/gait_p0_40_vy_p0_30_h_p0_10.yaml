problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.3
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
iterations: 12
solve_time_s: 13.050853826003731
dynamics_time_s: 4.119190865014389
cost:
  total: 4799.7356312715165
  torque: 4683.978243343228
  posture: 115.75738792828867
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.7638316969790253e-06
    stance_foot_height_m: 1.5023001561226268e-06
    rod_closure_m: 2.670719201347538e-10
    friction_cone_N: 9.80071359150427e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2889888907579832e-05
    average_torso_yaw_rad: 4.30335361493615e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.014827646038475e-12
    touchdown_foot_height_m: 8.985034938291392e-13
    impact_velocity_xy_mps: 6.473195026876488e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.118128143521972e-13
  worst_violation: 1.2889888907579832e-05
  forward_simulation:
    pelvis_deviation_m: 1.1253853724506213e-05
    swing_foot_deviation_m: 6.892389159107617e-05
    forward_sim_deviation_m: 6.892389159107617e-05
    integrator_steps: 102
  forward_sim_deviation_m: 6.892389159107617e-05
  periodicity_residual: 1.839756169630391e-08
  dynamics_residual_N: 0.24319902398629267
  pair:
    periodicity_a_to_b: 1.490218926036846e-08
    periodicity_b_to_a: 1.839756169630391e-08
    average_sagittal_velocity_mps: 0.3999999999999973
    average_lateral_velocity_mps: 0.3000000000000003
    average_sagittal_velocity_error_mps: 2.7200464103316335e-15
    average_lateral_velocity_error_mps: 3.3306690738754696e-16
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_30_h_p0_10
step_cost:
  total: 4915.179339815461
  torque: 4798.895193350805
  posture: 116.28414646465629
problem_key: 3e6d98d7f1bddbf9
