problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.2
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
iterations: 11
solve_time_s: 2.3877731510001468
dynamics_time_s: 0.6300239589691046
cost:
  total: 4437.67660447883
  torque: 4335.768405637276
  posture: 101.90819884155445
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4997032151002907e-06
    stance_foot_height_m: 1.0339717351828814e-06
    rod_closure_m: 1.1725231896519972e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.904520821630477e-06
    average_torso_yaw_rad: 2.6119990795161856e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.0627815572458382e-11
    touchdown_foot_height_m: 1.96037630573187e-12
    impact_velocity_xy_mps: 1.416656939326466e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.701928067011977e-13
  worst_violation: 8.904520821630477e-06
  forward_simulation:
    pelvis_deviation_m: 4.393465571445215e-06
    swing_foot_deviation_m: 3.2882161077893274e-05
    forward_sim_deviation_m: 3.2882161077893274e-05
    integrator_steps: 102
  forward_sim_deviation_m: 3.2882161077893274e-05
  periodicity_residual: 2.59369262733955e-08
  dynamics_residual_N: 0.3107687405075481
  pair:
    periodicity_a_to_b: 1.7711075162019085e-08
    periodicity_b_to_a: 2.59369262733955e-08
    average_sagittal_velocity_mps: 0.4000000000000021
    average_lateral_velocity_mps: 0.20000000000000032
    average_sagittal_velocity_error_mps: 2.0539125955565396e-15
    average_lateral_velocity_error_mps: 3.0531133177191805e-16
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_20_h_m0_10
step_cost:
  total: 4363.833386776822
  torque: 4265.925209751631
  posture: 97.90817702519172
problem_key: da6ad2ddb352633a
