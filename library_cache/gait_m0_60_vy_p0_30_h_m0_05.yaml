problem:
  speed_mps: -0.6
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
iterations: 17
solve_time_s: 4.893499158002669
dynamics_time_s: 1.1297170070029097
cost:
  total: 4118.67756779717
  torque: 3949.825910330669
  posture: 168.85165746650108
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.374842030082979e-07
    stance_foot_height_m: 1.326594712414142e-07
    rod_closure_m: 5.817013537523508e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1507214162216045e-07
    average_torso_yaw_rad: 3.6189918742378455e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1222623355460079e-11
    touchdown_foot_height_m: 9.852674232035952e-13
    impact_velocity_xy_mps: 1.1494740055628672e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.037215420448774e-14
  worst_violation: 3.6189918742378455e-07
  forward_simulation:
    pelvis_deviation_m: 7.885023046891237e-08
    swing_foot_deviation_m: 1.6897519515306138e-06
    forward_sim_deviation_m: 1.6897519515306138e-06
    integrator_steps: 108
  forward_sim_deviation_m: 1.6897519515306138e-06
  periodicity_residual: 4.225358986309491e-09
  dynamics_residual_N: 0.07508682059926741
  pair:
    periodicity_a_to_b: 3.8593117590579595e-09
    periodicity_b_to_a: 4.225358986309491e-09
    average_sagittal_velocity_mps: -0.5999999999999992
    average_lateral_velocity_mps: 0.30000000000000004
    average_sagittal_velocity_error_mps: 7.771561172376096e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_30_h_m0_05
step_cost:
  total: 4068.4969740683405
  torque: 3898.0468643958325
  posture: 170.4501096725081
problem_key: 6a9c1d2f4adb4cda
