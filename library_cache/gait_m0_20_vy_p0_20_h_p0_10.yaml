problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.2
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
iterations: 10
solve_time_s: 5.200712448997365
dynamics_time_s: 1.2355631129539688
cost:
  total: 4674.01892944397
  torque: 4588.951814697517
  posture: 85.06711474645343
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.50722079170918e-08
    stance_foot_height_m: 8.44953232589929e-08
    rod_closure_m: 1.1834355717610379e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.918433304952545e-08
    average_torso_yaw_rad: 3.4073986463704475e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.689253746011876e-11
    touchdown_foot_height_m: 1.6599638330561106e-12
    impact_velocity_xy_mps: 2.635701802210927e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.440892098500626e-16
  worst_violation: 3.4073986463704475e-07
  forward_simulation:
    pelvis_deviation_m: 1.0871559565958295e-07
    swing_foot_deviation_m: 3.0816143742745104e-06
    forward_sim_deviation_m: 3.0816143742745104e-06
    integrator_steps: 113
  forward_sim_deviation_m: 3.0816143742745104e-06
  periodicity_residual: 3.861256203663288e-09
  dynamics_residual_N: 0.06929978575630003
  pair:
    periodicity_a_to_b: 3.861256203663288e-09
    periodicity_b_to_a: 3.784032420739436e-09
    average_sagittal_velocity_mps: -0.20000000000000004
    average_lateral_velocity_mps: 0.19999999999999998
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_20_h_p0_10
step_cost:
  total: 4761.228828972365
  torque: 4675.322078195352
  posture: 85.90675077701209
problem_key: 00f8f96e900a0f53
