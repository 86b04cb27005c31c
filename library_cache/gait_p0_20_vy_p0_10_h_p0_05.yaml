problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.1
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
iterations: 9
solve_time_s: 4.417698106000898
dynamics_time_s: 1.202292229019804
cost:
  total: 4194.686798087645
  torque: 4119.872033110394
  posture: 74.81476497725095
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.760020494263493e-06
    stance_foot_height_m: 1.13108800191275e-06
    rod_closure_m: 1.8550849745224696e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.70183516594062e-06
    average_torso_yaw_rad: 3.082438091307326e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2316483605069655e-10
    touchdown_foot_height_m: 1.1960779588982007e-11
    impact_velocity_xy_mps: 1.2367271771018991e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1146417122631647e-11
  worst_violation: 8.70183516594062e-06
  forward_simulation:
    pelvis_deviation_m: 1.2428522312638299e-05
    swing_foot_deviation_m: 7.374832571309046e-05
    forward_sim_deviation_m: 7.374832571309046e-05
    integrator_steps: 101
  forward_sim_deviation_m: 7.374832571309046e-05
  periodicity_residual: 1.7407289831794515e-08
  dynamics_residual_N: 0.2948011191069675
  pair:
    periodicity_a_to_b: 1.609499400423431e-08
    periodicity_b_to_a: 1.7407289831794515e-08
    average_sagittal_velocity_mps: 0.20000000000000245
    average_lateral_velocity_mps: 0.09999999999999956
    average_sagittal_velocity_error_mps: 2.4424906541753444e-15
    average_lateral_velocity_error_mps: 4.440892098500626e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_m0_10_h_p0_05
step_cost:
  total: 4229.161347450504
  torque: 4154.024745359324
  posture: 75.13660209118024
problem_key: 70651d1ee55996bb
