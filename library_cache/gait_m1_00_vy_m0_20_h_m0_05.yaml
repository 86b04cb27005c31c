problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.2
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
iterations: 14
solve_time_s: 4.066913087001012
dynamics_time_s: 0.9356325989574543
cost:
  total: 4300.184403313506
  torque: 4144.016953051129
  posture: 156.1674502623763
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4726112344820574e-07
    stance_foot_height_m: 1.4726259482678028e-07
    rod_closure_m: 8.540368412468524e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.0585485157685668e-07
    average_torso_yaw_rad: 2.824502562262868e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.715758115882793e-11
    touchdown_foot_height_m: 1.976627195254821e-12
    impact_velocity_xy_mps: 1.1039644892685274e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0880185641326534e-14
  worst_violation: 2.824502562262868e-07
  forward_simulation:
    pelvis_deviation_m: 1.2080273362617407e-07
    swing_foot_deviation_m: 9.800072447706077e-07
    forward_sim_deviation_m: 9.800072447706077e-07
    integrator_steps: 92
  forward_sim_deviation_m: 9.800072447706077e-07
  periodicity_residual: 4.200195247161531e-09
  dynamics_residual_N: 0.10169940502652075
  pair:
    periodicity_a_to_b: 4.200195247161531e-09
    periodicity_b_to_a: 3.889509159193949e-09
    average_sagittal_velocity_mps: -1.0000000000000002
    average_lateral_velocity_mps: -0.19999999999999996
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_20_h_m0_05
step_cost:
  total: 4326.656257683808
  torque: 4171.027814384851
  posture: 155.62844329895663
problem_key: 3d40d0619a28a9a4
