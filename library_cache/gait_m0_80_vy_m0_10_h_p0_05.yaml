problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.1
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
iterations: 30
solve_time_s: 32.12234408700169
dynamics_time_s: 7.342046843019489
cost:
  total: 4332.4375048717275
  torque: 4197.411975547676
  posture: 135.02552932405172
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9536676453268953e-06
    stance_foot_height_m: 1.4755610924857554e-06
    rod_closure_m: 2.5347834942124337e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2302986135590484e-05
    average_torso_yaw_rad: 4.894529438107149e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.712740688868165e-11
    touchdown_foot_height_m: 7.80449316284404e-12
    impact_velocity_xy_mps: 1.4673227910488862e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.218048215738236e-14
  worst_violation: 1.2302986135590484e-05
  forward_simulation:
    pelvis_deviation_m: 1.4825165732012887e-05
    swing_foot_deviation_m: 0.00018960202389891746
    forward_sim_deviation_m: 0.00018960202389891746
    integrator_steps: 102
  forward_sim_deviation_m: 0.00018960202389891746
  periodicity_residual: 1.6623177889751872e-07
  dynamics_residual_N: 0.45789343022537743
  pair:
    periodicity_a_to_b: 2.7013604242398515e-08
    periodicity_b_to_a: 1.6623177889751872e-07
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: -0.09999999999999995
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_80_vy_p0_10_h_p0_05
step_cost:
  total: 4304.611761780223
  torque: 4171.581996694619
  posture: 133.02976508560388
problem_key: a6b62707c962d289
