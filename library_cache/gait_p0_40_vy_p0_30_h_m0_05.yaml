problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.3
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
iterations: 19
solve_time_s: 4.992484732996672
dynamics_time_s: 1.3682869109979947
cost:
  total: 4232.382988340307
  torque: 4123.022544444293
  posture: 109.36044389601331
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.557306074325922e-08
    stance_foot_height_m: 7.761060350636173e-08
    rod_closure_m: 5.287337234705092e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.696856002935821e-07
    average_torso_yaw_rad: 2.0846036418971717e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.893225731597029e-14
    touchdown_foot_height_m: 2.5232593792168245e-13
    impact_velocity_xy_mps: 1.2298016554765367e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.4646951146678475e-14
  worst_violation: 2.0846036418971717e-07
  forward_simulation:
    pelvis_deviation_m: 3.5714795150310546e-07
    swing_foot_deviation_m: 4.853520962096379e-06
    forward_sim_deviation_m: 4.853520962096379e-06
    integrator_steps: 107
  forward_sim_deviation_m: 4.853520962096379e-06
  periodicity_residual: 4.250678253825413e-09
  dynamics_residual_N: 0.06604319213135312
  pair:
    periodicity_a_to_b: 4.138532849751186e-09
    periodicity_b_to_a: 4.250678253825413e-09
    average_sagittal_velocity_mps: 0.3999999999999999
    average_lateral_velocity_mps: 0.30000000000000004
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_30_h_m0_05
step_cost:
  total: 4106.155284992619
  torque: 3999.444350396842
  posture: 106.71093459577784
problem_key: 74847c07b8c68a09
