problem:
  speed_mps: 0.5
  lateral_speed_mps: 0.3
  step_height_m: 0.05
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
iterations: 31
solve_time_s: 8.147810622998804
dynamics_time_s: 1.830138871948293
cost:
  total: 4335.939045272577
  torque: 4178.042188504087
  posture: 157.8968567684895
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7280519891416102e-07
    stance_foot_height_m: 1.7280622147813895e-07
    rod_closure_m: 1.527140636170543e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.8457666575314657e-07
    average_torso_yaw_rad: 2.603604055593199e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.126794663103397e-12
    touchdown_foot_height_m: 5.120348589571222e-13
    impact_velocity_xy_mps: 1.8873143011518406e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.592326932761353e-14
  worst_violation: 2.603604055593199e-07
  forward_simulation:
    pelvis_deviation_m: 8.39224527750641e-07
    swing_foot_deviation_m: 1.4283062767439855e-05
    forward_sim_deviation_m: 1.4283062767439855e-05
    integrator_steps: 101
  forward_sim_deviation_m: 1.4283062767439855e-05
  periodicity_residual: 4.132699960024411e-09
  dynamics_residual_N: 0.131477014458385
  pair:
    periodicity_a_to_b: 4.132699960024411e-09
    periodicity_b_to_a: 3.977822959910782e-09
    average_sagittal_velocity_mps: 0.49999999999999467
    average_lateral_velocity_mps: 0.30000000000000104
    average_sagittal_velocity_error_mps: 5.329070518200751e-15
    average_lateral_velocity_error_mps: 1.0547118733938987e-15
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_m0_30_h_p0_05
step_cost:
  total: 4396.567304919299
  torque: 4242.208881673369
  posture: 154.35842324593023
problem_key: 9e6afeaeca977c5c
