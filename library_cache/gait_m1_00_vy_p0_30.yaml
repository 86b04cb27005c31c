problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.3
  step_height_m: 0.0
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
iterations: 19
solve_time_s: 7.384217895996699
dynamics_time_s: 2.5566510359640233
cost:
  total: 4121.668192065504
  torque: 3951.838435777039
  posture: 169.8297562884643
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.6372551349417304e-06
    stance_foot_height_m: 1.8380473846904555e-06
    rod_closure_m: 2.461240100615214e-10
    friction_cone_N: 2.311020324793808e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2615197739319036e-05
    average_torso_yaw_rad: 2.2385406242097887e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.1539850926300486e-11
    touchdown_foot_height_m: 3.843980689310911e-12
    impact_velocity_xy_mps: 5.573229377997535e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.5860203695392556e-13
  worst_violation: 1.2615197739319036e-05
  forward_simulation:
    pelvis_deviation_m: 1.6956081253834785e-05
    swing_foot_deviation_m: 0.0002677412192085005
    forward_sim_deviation_m: 0.0002677412192085005
    integrator_steps: 101
  forward_sim_deviation_m: 0.0002677412192085005
  periodicity_residual: 2.9719590824428543e-07
  dynamics_residual_N: 0.5425466318016596
  pair:
    periodicity_a_to_b: 2.9719590824428543e-07
    periodicity_b_to_a: 2.5059596675536255e-08
    average_sagittal_velocity_mps: -0.9999999999999994
    average_lateral_velocity_mps: 0.30000000000000004
    average_sagittal_velocity_error_mps: 5.551115123125783e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_30
step_cost:
  total: 4148.698248749056
  torque: 3974.6970659887547
  posture: 174.00118276030102
problem_key: deac1a3a6afd508b
