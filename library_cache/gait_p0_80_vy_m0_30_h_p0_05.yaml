problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.3
  step_height_m: 0.05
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
iterations: 22
solve_time_s: 5.548249188999762
dynamics_time_s: 1.4356162580224918
cost:
  total: 4519.906773512957
  torque: 4339.951360105941
  posture: 179.9554134070168
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.378382881445095e-07
    stance_foot_height_m: 1.2141247753699735e-07
    rod_closure_m: 8.79009087739746e-11
    friction_cone_N: 1.24139668712006e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2948520196463493e-07
    average_torso_yaw_rad: 4.718324712242681e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.7980371255202574e-13
    touchdown_foot_height_m: 7.211106711757509e-13
    impact_velocity_xy_mps: 2.671761249739557e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-16
  worst_violation: 4.718324712242681e-07
  forward_simulation:
    pelvis_deviation_m: 3.4591803531853826e-07
    swing_foot_deviation_m: 5.070714394433736e-06
    forward_sim_deviation_m: 5.070714394433736e-06
    integrator_steps: 110
  forward_sim_deviation_m: 5.070714394433736e-06
  periodicity_residual: 3.728685804560428e-09
  dynamics_residual_N: 0.1077524330310844
  pair:
    periodicity_a_to_b: 3.6931715463595083e-09
    periodicity_b_to_a: 3.728685804560428e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: -0.30000000000000004
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_30_h_p0_05
step_cost:
  total: 4481.359296705705
  torque: 4297.428054648213
  posture: 183.93124205749166
problem_key: 62a0606542212d7b
