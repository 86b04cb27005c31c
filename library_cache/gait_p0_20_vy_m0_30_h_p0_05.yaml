problem:
  speed_mps: 0.2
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
iterations: 9
solve_time_s: 2.193076862997259
dynamics_time_s: 0.5246268240589416
cost:
  total: 4414.038865191922
  torque: 4304.7203512874985
  posture: 109.3185139044234
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.831493636396459e-08
    stance_foot_height_m: 5.492920500393961e-08
    rod_closure_m: 6.039746480723807e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 3.344638830070944e-08
    average_torso_yaw_rad: 3.5740800312188516e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.332288977805022e-10
    touchdown_foot_height_m: 1.2085103751058313e-11
    impact_velocity_xy_mps: 1.9027409639202353e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6986412276764895e-13
  worst_violation: 3.5740800312188516e-07
  forward_simulation:
    pelvis_deviation_m: 9.534958677230222e-08
    swing_foot_deviation_m: 2.159696935649491e-06
    forward_sim_deviation_m: 2.159696935649491e-06
    integrator_steps: 116
  forward_sim_deviation_m: 2.159696935649491e-06
  periodicity_residual: 4.0472309947858776e-09
  dynamics_residual_N: 0.04749129352308046
  pair:
    periodicity_a_to_b: 3.928634084715554e-09
    periodicity_b_to_a: 4.0472309947858776e-09
    average_sagittal_velocity_mps: 0.2000000000000001
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_30_h_p0_05
step_cost:
  total: 4246.499831040038
  torque: 4139.817345821109
  posture: 106.68248521892944
problem_key: d0b0e2685fef7cd7
