problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.3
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
iterations: 9
solve_time_s: 6.490927077000379
dynamics_time_s: 1.819040907015733
cost:
  total: 4834.21935657024
  torque: 4666.932422427699
  posture: 167.28693414254178
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.268085234583995e-06
    stance_foot_height_m: 2.0918878517739437e-06
    rod_closure_m: 2.7230884214191065e-10
    friction_cone_N: 3.2330452726212043e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.183232781002551e-05
    average_torso_yaw_rad: 4.805108868688023e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.46131209712427e-11
    touchdown_foot_height_m: 8.454598132701108e-12
    impact_velocity_xy_mps: 5.709774250628463e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.780798145200606e-12
  worst_violation: 1.183232781002551e-05
  forward_simulation:
    pelvis_deviation_m: 1.6160211061767443e-05
    swing_foot_deviation_m: 0.00011385839705695187
    forward_sim_deviation_m: 0.00011385839705695187
    integrator_steps: 102
  forward_sim_deviation_m: 0.00011385839705695187
  periodicity_residual: 2.1129275662445934e-08
  dynamics_residual_N: 0.6580720915595535
  pair:
    periodicity_a_to_b: 2.1129275662445934e-08
    periodicity_b_to_a: 1.6505675493050376e-08
    average_sagittal_velocity_mps: 0.600000000000005
    average_lateral_velocity_mps: -0.29999999999999966
    average_sagittal_velocity_error_mps: 4.9960036108132044e-15
    average_lateral_velocity_error_mps: 3.3306690738754696e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_30_h_p0_10
step_cost:
  total: 4775.079823523665
  torque: 4605.1831061402245
  posture: 169.89671738344114
problem_key: 4e071713dc5657f6
