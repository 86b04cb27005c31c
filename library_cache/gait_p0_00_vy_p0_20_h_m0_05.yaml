problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.2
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
iterations: 10
solve_time_s: 4.447279580999748
dynamics_time_s: 1.0506050659678294
cost:
  total: 4149.220381587482
  torque: 4067.8177420480692
  posture: 81.40263953941269
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.834320160995169e-08
    stance_foot_height_m: 5.7405757251938194e-08
    rod_closure_m: 4.202382886120404e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.893838565835445e-08
    average_torso_yaw_rad: 2.571172464630074e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.836364536272594e-11
    touchdown_foot_height_m: 1.8356635655969455e-12
    impact_velocity_xy_mps: 1.5474808500587356e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.327471962526033e-15
  worst_violation: 2.571172464630074e-07
  forward_simulation:
    pelvis_deviation_m: 1.1034960562838692e-07
    swing_foot_deviation_m: 1.512726559148841e-06
    forward_sim_deviation_m: 1.512726559148841e-06
    integrator_steps: 112
  forward_sim_deviation_m: 1.512726559148841e-06
  periodicity_residual: 4.264281205923481e-09
  dynamics_residual_N: 0.028096210529550802
  pair:
    periodicity_a_to_b: 4.126296304640675e-09
    periodicity_b_to_a: 4.264281205923481e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_20_h_m0_05
step_cost:
  total: 4057.4619485591616
  torque: 3977.486981652146
  posture: 79.97496690701574
problem_key: 369c00f703e1e7de
