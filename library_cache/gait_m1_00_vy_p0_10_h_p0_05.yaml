problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.1
  step_height_m: 0.05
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
iterations: 40
solve_time_s: 19.389455060998444
dynamics_time_s: 5.460073128931981
cost:
  total: 4488.943906390293
  torque: 4353.844836721577
  posture: 135.09906966871569
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.9497872022499205e-06
    stance_foot_height_m: 2.010084694609171e-06
    rod_closure_m: 3.1699365354853626e-10
    friction_cone_N: 2.188656773015408e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3098471951357332e-05
    average_torso_yaw_rad: 2.5134103036252714e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.541344614519124e-11
    touchdown_foot_height_m: 7.199345286590386e-12
    impact_velocity_xy_mps: 5.940786057534453e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.1522341120980855e-14
  worst_violation: 1.3098471951357332e-05
  forward_simulation:
    pelvis_deviation_m: 2.2415198473114372e-05
    swing_foot_deviation_m: 0.0002986494298444222
    forward_sim_deviation_m: 0.0002986494298444222
    integrator_steps: 103
  forward_sim_deviation_m: 0.0002986494298444222
  periodicity_residual: 8.882774246155023e-07
  dynamics_residual_N: 0.40856192950297654
  pair:
    periodicity_a_to_b: 8.882774246155023e-07
    periodicity_b_to_a: 3.6193256280903086e-08
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.09999999999999988
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.249000902703301e-16
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_m0_10_h_p0_05
step_cost:
  total: 4517.48916656852
  torque: 4380.327115067421
  posture: 137.16205150109926
problem_key: 55c3c578208ccc77
