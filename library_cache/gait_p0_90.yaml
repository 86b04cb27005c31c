problem:
  speed_mps: 0.9
  lateral_speed_mps: 0.0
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
iterations: 9
solve_time_s: 1.8680484270007582
dynamics_time_s: 0.487308447030955
cost:
  total: 4090.2042393158786
  torque: 3958.4932571392683
  posture: 131.7109821766104
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.2896765673532937e-06
    stance_foot_height_m: 1.1583342587467849e-06
    rod_closure_m: 1.345255018492253e-10
    friction_cone_N: 2.19625188083067e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.534595196918592e-06
    average_torso_yaw_rad: 6.200510883490502e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.244107244428876e-10
    touchdown_foot_height_m: 1.372572194791033e-11
    impact_velocity_xy_mps: 6.275424624391235e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.220446049250313e-16
    unit_quaternion: 9.947598300641403e-14
  worst_violation: 9.534595196918592e-06
  forward_simulation:
    pelvis_deviation_m: 8.323430319853877e-06
    swing_foot_deviation_m: 4.782327626613664e-05
    forward_sim_deviation_m: 4.782327626613664e-05
    integrator_steps: 101
  forward_sim_deviation_m: 4.782327626613664e-05
  periodicity_residual: 2.4964048161990604e-08
  dynamics_residual_N: 0.5764041407077514
initial_guess: warm-primal-dual
problem_key: 75539ac89c852351
