problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.2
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
iterations: 11
solve_time_s: 10.25230728599854
dynamics_time_s: 2.904030845995294
cost:
  total: 4698.857817240307
  torque: 4593.126935986218
  posture: 105.7308812540879
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.9162225114592877e-06
    stance_foot_height_m: 1.412856732184442e-06
    rod_closure_m: 2.711929569798599e-10
    friction_cone_N: 4.862460761519183e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1265444075056127e-05
    average_torso_yaw_rad: 4.025627237103351e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.5769936509353025e-11
    touchdown_foot_height_m: 5.282552173468957e-12
    impact_velocity_xy_mps: 1.2350820366435755e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.503819291315267e-11
  worst_violation: 1.1265444075056127e-05
  forward_simulation:
    pelvis_deviation_m: 1.0802318589073374e-05
    swing_foot_deviation_m: 5.585493663155132e-05
    forward_sim_deviation_m: 5.585493663155132e-05
    integrator_steps: 101
  forward_sim_deviation_m: 5.585493663155132e-05
  periodicity_residual: 1.7951403474825156e-08
  dynamics_residual_N: 0.24815016943079904
  pair:
    periodicity_a_to_b: 1.5769731520620667e-08
    periodicity_b_to_a: 1.7951403474825156e-08
    average_sagittal_velocity_mps: 0.40000000000000935
    average_lateral_velocity_mps: 0.19999999999999787
    average_sagittal_velocity_error_mps: 9.325873406851315e-15
    average_lateral_velocity_error_mps: 2.1371793224034263e-15
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_20_h_p0_10
step_cost:
  total: 4753.851422775727
  torque: 4649.306607018716
  posture: 104.54481575701122
problem_key: a92e3e7d8403b517
