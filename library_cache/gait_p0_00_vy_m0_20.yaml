problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.2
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
solve_time_s: 5.833328172004258
dynamics_time_s: 1.517051845054084
cost:
  total: 3859.8574797477067
  torque: 3787.7572038735148
  posture: 72.10027587419171
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.2203085556375965e-06
    stance_foot_height_m: 5.123386038197175e-07
    rod_closure_m: 1.397818527593131e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.185302830537267e-06
    average_torso_yaw_rad: 2.5958434593578706e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.141987884325938e-11
    touchdown_foot_height_m: 5.8361787624860995e-12
    impact_velocity_xy_mps: 2.998447930918635e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6076029396572267e-12
  worst_violation: 9.185302830537267e-06
  forward_simulation:
    pelvis_deviation_m: 1.1467972077895785e-05
    swing_foot_deviation_m: 9.600551815720704e-05
    forward_sim_deviation_m: 9.600551815720704e-05
    integrator_steps: 100
  forward_sim_deviation_m: 9.600551815720704e-05
  periodicity_residual: 2.1247410719738014e-08
  dynamics_residual_N: 0.11448254757260656
  pair:
    periodicity_a_to_b: 2.1247410719738014e-08
    periodicity_b_to_a: 1.396302595768617e-08
    average_sagittal_velocity_mps: 6.418476861114186e-16
    average_lateral_velocity_mps: -0.2000000000000017
    average_sagittal_velocity_error_mps: 6.418476861114186e-16
    average_lateral_velocity_error_mps: 1.6930901125533637e-15
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_20
step_cost:
  total: 3858.9384084122735
  torque: 3786.21790113279
  posture: 72.72050727948361
problem_key: 80b95bf87254d7be
