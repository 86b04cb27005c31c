problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.1
  step_height_m: -0.05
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
solve_time_s: 5.218375533004291
dynamics_time_s: 1.3910344429896213
cost:
  total: 4065.817106461853
  torque: 3990.4604904021608
  posture: 75.35661605969224
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.3329079767857595e-06
    stance_foot_height_m: 6.724092387333513e-07
    rod_closure_m: 1.0876433087503301e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.195105878450399e-06
    average_torso_yaw_rad: 2.1662435869848986e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2634333143060827e-11
    touchdown_foot_height_m: 1.2061185383771544e-12
    impact_velocity_xy_mps: 3.870583107495884e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.3988810110276972e-14
  worst_violation: 9.195105878450399e-06
  forward_simulation:
    pelvis_deviation_m: 8.908561001756675e-06
    swing_foot_deviation_m: 6.125135741249992e-05
    forward_sim_deviation_m: 6.125135741249992e-05
    integrator_steps: 100
  forward_sim_deviation_m: 6.125135741249992e-05
  periodicity_residual: 1.9577057641662066e-08
  dynamics_residual_N: 0.23021932007142354
  pair:
    periodicity_a_to_b: 1.9577057641662066e-08
    periodicity_b_to_a: 1.7034581412112004e-08
    average_sagittal_velocity_mps: 0.20000000000000007
    average_lateral_velocity_mps: -0.09999999999999999
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_p0_10_h_m0_05
step_cost:
  total: 4100.182114536992
  torque: 4023.9086683708806
  posture: 76.27344616611178
problem_key: a643eab5821e4778
