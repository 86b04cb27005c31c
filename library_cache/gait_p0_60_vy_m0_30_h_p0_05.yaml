problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.3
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
solve_time_s: 9.10932137099735
dynamics_time_s: 2.420473648016923
cost:
  total: 4397.510281827479
  torque: 4234.037119306438
  posture: 163.47316252104147
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.921218357043731e-06
    stance_foot_height_m: 1.2954809611720464e-06
    rod_closure_m: 2.0682799917182138e-10
    friction_cone_N: 6.962897186846948e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1675573038998615e-05
    average_torso_yaw_rad: 4.5501810820819215e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2963270594415884e-10
    touchdown_foot_height_m: 2.053980596716798e-11
    impact_velocity_xy_mps: 2.3699930906673217e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.857536677922326e-13
  worst_violation: 1.1675573038998615e-05
  forward_simulation:
    pelvis_deviation_m: 1.2327182326392481e-05
    swing_foot_deviation_m: 7.903281938307379e-05
    forward_sim_deviation_m: 7.903281938307379e-05
    integrator_steps: 101
  forward_sim_deviation_m: 7.903281938307379e-05
  periodicity_residual: 3.1741370865034924e-08
  dynamics_residual_N: 0.6025162509591624
  pair:
    periodicity_a_to_b: 3.1741370865034924e-08
    periodicity_b_to_a: 1.9213097335324392e-08
    average_sagittal_velocity_mps: 0.5999999999999914
    average_lateral_velocity_mps: -0.30000000000000315
    average_sagittal_velocity_error_mps: 8.548717289613705e-15
    average_lateral_velocity_error_mps: 3.164135620181696e-15
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_30_h_p0_05
step_cost:
  total: 4347.02978226622
  torque: 4180.294937463107
  posture: 166.73484480311222
problem_key: f9734575162f2488
