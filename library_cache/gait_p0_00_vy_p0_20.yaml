problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.2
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
iterations: 11
solve_time_s: 11.104173157000332
dynamics_time_s: 3.427588997001294
cost:
  total: 3859.857479747511
  torque: 3787.7572038660032
  posture: 72.10027588150786
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9248321326964524e-06
    stance_foot_height_m: 4.067939229704387e-07
    rod_closure_m: 1.1544432076959765e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.980062139486815e-06
    average_torso_yaw_rad: 2.601892608062196e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.7355548352580086e-11
    touchdown_foot_height_m: 1.9594395550548427e-12
    impact_velocity_xy_mps: 1.4718344598652067e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6260326418660043e-12
  worst_violation: 7.980062139486815e-06
  forward_simulation:
    pelvis_deviation_m: 1.13279137425956e-05
    swing_foot_deviation_m: 8.232507454963876e-05
    forward_sim_deviation_m: 8.232507454963876e-05
    integrator_steps: 99
  forward_sim_deviation_m: 8.232507454963876e-05
  periodicity_residual: 2.1247412274050248e-08
  dynamics_residual_N: 0.18221969042582753
  pair:
    periodicity_a_to_b: 1.3963026179730775e-08
    periodicity_b_to_a: 2.1247412274050248e-08
    average_sagittal_velocity_mps: 6.591949208711867e-16
    average_lateral_velocity_mps: 0.20000000000000173
    average_sagittal_velocity_error_mps: 6.591949208711867e-16
    average_lateral_velocity_error_mps: 1.7208456881689926e-15
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_20
step_cost:
  total: 3860.776551118566
  torque: 3789.2965066361608
  posture: 71.48004448240525
problem_key: 25359a0cfe589569
