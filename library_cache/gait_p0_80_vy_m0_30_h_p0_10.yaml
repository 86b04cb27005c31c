problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.3
  step_height_m: 0.1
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
solve_time_s: 6.9881446520012105
dynamics_time_s: 2.148943968983076
cost:
  total: 4966.853211759773
  torque: 4786.160288097272
  posture: 180.69292366250085
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.9345974350558635e-06
    stance_foot_height_m: 2.325984913516266e-06
    rod_closure_m: 2.930162779080092e-10
    friction_cone_N: 5.088179816401095e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1922900114397882e-05
    average_torso_yaw_rad: 5.991623395627983e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.753260662897499e-11
    touchdown_foot_height_m: 3.3008179523008607e-12
    impact_velocity_xy_mps: 2.5191515540257114e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.995204332975845e-15
  worst_violation: 1.1922900114397882e-05
  forward_simulation:
    pelvis_deviation_m: 1.5105359468733553e-05
    swing_foot_deviation_m: 0.00010840984450189437
    forward_sim_deviation_m: 0.00010840984450189437
    integrator_steps: 102
  forward_sim_deviation_m: 0.00010840984450189437
  periodicity_residual: 2.2986957670667607e-08
  dynamics_residual_N: 0.700878393195989
  pair:
    periodicity_a_to_b: 2.2986957670667607e-08
    periodicity_b_to_a: 1.7686583309028947e-08
    average_sagittal_velocity_mps: 0.8000000000000003
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_30_h_p0_10
step_cost:
  total: 4921.331435419153
  torque: 4736.865804174462
  posture: 184.46563124469182
problem_key: 9d258aefc015536c
