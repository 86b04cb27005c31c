problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.3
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
iterations: 18
solve_time_s: 15.084415448996879
dynamics_time_s: 4.830068554962054
cost:
  total: 4539.402296054412
  torque: 4427.658775414146
  posture: 111.74352064026644
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.38677230980744e-06
    stance_foot_height_m: 1.0476985758400836e-06
    rod_closure_m: 1.206362787442572e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.986329834908216e-06
    average_torso_yaw_rad: 2.624236161707927e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.553310437922828e-11
    touchdown_foot_height_m: 1.4442336215836349e-12
    impact_velocity_xy_mps: 3.273714632712199e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1657341758564144e-12
  worst_violation: 7.986329834908216e-06
  forward_simulation:
    pelvis_deviation_m: 4.2488924017401975e-06
    swing_foot_deviation_m: 3.581385111660176e-05
    forward_sim_deviation_m: 3.581385111660176e-05
    integrator_steps: 102
  forward_sim_deviation_m: 3.581385111660176e-05
  periodicity_residual: 3.0932414185613766e-08
  dynamics_residual_N: 0.2991668280676478
  pair:
    periodicity_a_to_b: 1.5898653615842306e-08
    periodicity_b_to_a: 3.0932414185613766e-08
    average_sagittal_velocity_mps: 0.400000000000001
    average_lateral_velocity_mps: 0.3000000000000004
    average_sagittal_velocity_error_mps: 9.992007221626409e-16
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_30_h_m0_10
step_cost:
  total: 4414.26866660348
  torque: 4306.5242484943965
  posture: 107.74441810908294
problem_key: 6e74f8f034a739cf
