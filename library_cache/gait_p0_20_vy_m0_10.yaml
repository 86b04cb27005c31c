problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.1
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
iterations: 13
solve_time_s: 9.999036516994238
dynamics_time_s: 2.757893198009697
cost:
  total: 3763.3801157178495
  torque: 3697.5039690560225
  posture: 65.8761466618273
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.1584960006880713e-06
    stance_foot_height_m: 5.344716986835363e-07
    rod_closure_m: 1.3531287201828945e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.216908484105626e-06
    average_torso_yaw_rad: 2.505882372850869e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.122131930967595e-11
    touchdown_foot_height_m: 2.293443213119417e-12
    impact_velocity_xy_mps: 3.896938327585531e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7212897773788427e-12
  worst_violation: 9.216908484105626e-06
  forward_simulation:
    pelvis_deviation_m: 1.0470136058039658e-05
    swing_foot_deviation_m: 5.991620841623674e-05
    forward_sim_deviation_m: 5.991620841623674e-05
    integrator_steps: 100
  forward_sim_deviation_m: 5.991620841623674e-05
  periodicity_residual: 2.2560580070773995e-08
  dynamics_residual_N: 0.3033039947942555
  pair:
    periodicity_a_to_b: 2.2560580070773995e-08
    periodicity_b_to_a: 1.6951256842645535e-08
    average_sagittal_velocity_mps: 0.20000000000000004
    average_lateral_velocity_mps: -0.10000000000000053
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 5.273559366969494e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_p0_10
step_cost:
  total: 3760.695517844393
  torque: 3694.4712054820584
  posture: 66.22431236233487
problem_key: d21df2a80ac7ef22
