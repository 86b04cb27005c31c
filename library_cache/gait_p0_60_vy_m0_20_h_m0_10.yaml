problem:
  speed_mps: 0.6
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
iterations: 13
solve_time_s: 9.612621741005569
dynamics_time_s: 2.771917644000496
cost:
  total: 4509.239310266621
  torque: 4359.78624014126
  posture: 149.4530701253609
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.6517157526023682e-06
    stance_foot_height_m: 1.1820765766015762e-06
    rod_closure_m: 1.3891054972958727e-10
    friction_cone_N: 2.5422799258348366e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0266093774221134e-05
    average_torso_yaw_rad: 3.982340416187457e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.24814063078283e-12
    touchdown_foot_height_m: 1.0307033004863797e-12
    impact_velocity_xy_mps: 5.1514348342607263e-14
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.9968028886505635e-15
  worst_violation: 1.0266093774221134e-05
  forward_simulation:
    pelvis_deviation_m: 7.4624896948869996e-06
    swing_foot_deviation_m: 4.192570450199682e-05
    forward_sim_deviation_m: 4.192570450199682e-05
    integrator_steps: 102
  forward_sim_deviation_m: 4.192570450199682e-05
  periodicity_residual: 2.7688821013782672e-08
  dynamics_residual_N: 0.4076317574868078
  pair:
    periodicity_a_to_b: 2.7688821013782672e-08
    periodicity_b_to_a: 2.0184593552130536e-08
    average_sagittal_velocity_mps: 0.5999999999999999
    average_lateral_velocity_mps: -0.20000000000000007
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_20_h_m0_10
step_cost:
  total: 4569.641190507161
  torque: 4414.245460460029
  posture: 155.39573004713202
problem_key: a47998f977884a56
