problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.3
  step_height_m: 0.0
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
iterations: 22
solve_time_s: 6.096076567999262
dynamics_time_s: 1.313022486945556
cost:
  total: 3921.4060452016456
  torque: 3821.411335080835
  posture: 99.99471012081038
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.986895921354488e-08
    stance_foot_height_m: 6.240461836864997e-08
    rod_closure_m: 4.0964120984199326e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.6340325641400977e-07
    average_torso_yaw_rad: 2.8295293896763926e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.516429410272224e-14
    touchdown_foot_height_m: 2.861461068093263e-13
    impact_velocity_xy_mps: 1.2156834783630388e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1102230246251565e-16
  worst_violation: 2.8295293896763926e-07
  forward_simulation:
    pelvis_deviation_m: 7.212031876268453e-07
    swing_foot_deviation_m: 1.0323725436198411e-05
    forward_sim_deviation_m: 1.0323725436198411e-05
    integrator_steps: 105
  forward_sim_deviation_m: 1.0323725436198411e-05
  periodicity_residual: 4.272779685621231e-09
  dynamics_residual_N: 0.12475604040623622
  pair:
    periodicity_a_to_b: 4.146906817936724e-09
    periodicity_b_to_a: 4.272779685621231e-09
    average_sagittal_velocity_mps: 0.4000000000000001
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_30
step_cost:
  total: 3940.3297087050514
  torque: 3840.502779896102
  posture: 99.82692880894962
problem_key: 1b0090dd71e50a8a
