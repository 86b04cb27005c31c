problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.3
  step_height_m: 0.1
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
iterations: 15
solve_time_s: 4.952229731999978
dynamics_time_s: 1.2776634760157322
cost:
  total: 4722.840347117194
  torque: 4556.277443928073
  posture: 166.56290318912147
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.364215667098989e-07
    stance_foot_height_m: 1.0853392298781905e-07
    rod_closure_m: 1.4899892430975115e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.051783880094564e-08
    average_torso_yaw_rad: 4.200243424953582e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.416292950928775e-11
    touchdown_foot_height_m: 1.3250511798901243e-12
    impact_velocity_xy_mps: 1.4262840040968339e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.038813976123492e-14
  worst_violation: 4.200243424953582e-07
  forward_simulation:
    pelvis_deviation_m: 2.0059016502948666e-07
    swing_foot_deviation_m: 3.7822684818154527e-06
    forward_sim_deviation_m: 3.7822684818154527e-06
    integrator_steps: 113
  forward_sim_deviation_m: 3.7822684818154527e-06
  periodicity_residual: 3.834742523523005e-09
  dynamics_residual_N: 0.09938239227167145
  pair:
    periodicity_a_to_b: 3.690802774514168e-09
    periodicity_b_to_a: 3.834742523523005e-09
    average_sagittal_velocity_mps: -0.5999999999999992
    average_lateral_velocity_mps: 0.30000000000000027
    average_sagittal_velocity_error_mps: 7.771561172376096e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_30_h_p0_10
step_cost:
  total: 4805.4634263281505
  torque: 4630.879539018718
  posture: 174.58388730943247
problem_key: c5adea863cf3aa47
