problem:
  speed_mps: -0.5
  lateral_speed_mps: -0.3
  step_height_m: -0.05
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
iterations: 28
solve_time_s: 7.576769403996877
dynamics_time_s: 1.790274077000504
cost:
  total: 4092.987519663484
  torque: 3935.17665984392
  posture: 157.8108598195639
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6412782491426192e-07
    stance_foot_height_m: 1.6412975350349468e-07
    rod_closure_m: 9.824652202894413e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.9191655396233936e-07
    average_torso_yaw_rad: 2.4008307380769117e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.9316402267062054e-11
    touchdown_foot_height_m: 2.76010464483889e-12
    impact_velocity_xy_mps: 2.991096259563619e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5187850976872141e-13
  worst_violation: 2.4008307380769117e-07
  forward_simulation:
    pelvis_deviation_m: 1.3681832367593683e-07
    swing_foot_deviation_m: 7.219168365579394e-06
    forward_sim_deviation_m: 7.219168365579394e-06
    integrator_steps: 103
  forward_sim_deviation_m: 7.219168365579394e-06
  periodicity_residual: 4.35597217324224e-09
  dynamics_residual_N: 0.23323026422414372
  pair:
    periodicity_a_to_b: 4.35597217324224e-09
    periodicity_b_to_a: 4.002393860780273e-09
    average_sagittal_velocity_mps: -0.49999999999999517
    average_lateral_velocity_mps: -0.3000000000000016
    average_sagittal_velocity_error_mps: 4.829470157119431e-15
    average_lateral_velocity_error_mps: 1.609823385706477e-15
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_p0_30_h_m0_05
step_cost:
  total: 4154.623195031803
  torque: 3998.7965955328973
  posture: 155.82659949890603
problem_key: f74553439e6adac1
