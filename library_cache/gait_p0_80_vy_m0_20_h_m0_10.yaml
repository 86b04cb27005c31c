problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.2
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
solve_time_s: 7.699335028002679
dynamics_time_s: 2.0268674429753446
cost:
  total: 4644.880406649842
  torque: 4491.201770542178
  posture: 153.6786361076645
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.6351881170505465e-06
    stance_foot_height_m: 1.4307324846044023e-06
    rod_closure_m: 1.6696832805251915e-10
    friction_cone_N: 4.62623035239367e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0208167592680445e-05
    average_torso_yaw_rad: 4.7526867341619525e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.2944112190829764e-10
    touchdown_foot_height_m: 3.3848784886103545e-11
    impact_velocity_xy_mps: 4.0948897050974153e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.1300296516055823e-13
  worst_violation: 1.0208167592680445e-05
  forward_simulation:
    pelvis_deviation_m: 7.630045784441557e-06
    swing_foot_deviation_m: 5.2922786334937145e-05
    forward_sim_deviation_m: 5.2922786334937145e-05
    integrator_steps: 103
  forward_sim_deviation_m: 5.2922786334937145e-05
  periodicity_residual: 3.183183538979506e-08
  dynamics_residual_N: 0.46525198812936
  pair:
    periodicity_a_to_b: 3.183183538979506e-08
    periodicity_b_to_a: 2.137973931226611e-08
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: -0.20000000000000018
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_20_h_m0_10
step_cost:
  total: 4705.3904517915
  torque: 4545.914092769562
  posture: 159.47635902193778
problem_key: 3ae04806290f36f5
