problem:
  speed_mps: 0.5
  lateral_speed_mps: 0.3
  step_height_m: -0.1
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
iterations: 27
solve_time_s: 6.171348415999091
dynamics_time_s: 1.4664225150409038
cost:
  total: 4502.031237552119
  torque: 4335.415884789139
  posture: 166.61535276297934
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.69447084003016e-07
    stance_foot_height_m: 1.2825419555551054e-07
    rod_closure_m: 9.62627755285439e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.0124708652829323e-07
    average_torso_yaw_rad: 1.833480971224783e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.454040393338751e-12
    touchdown_foot_height_m: 1.957323192414151e-13
    impact_velocity_xy_mps: 1.1841532095158147e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.8207657603852567e-14
  worst_violation: 2.0124708652829323e-07
  forward_simulation:
    pelvis_deviation_m: 7.286911766543774e-07
    swing_foot_deviation_m: 1.5060921022244551e-05
    forward_sim_deviation_m: 1.5060921022244551e-05
    integrator_steps: 106
  forward_sim_deviation_m: 1.5060921022244551e-05
  periodicity_residual: 4.406959019931378e-09
  dynamics_residual_N: 0.20290434533642276
  pair:
    periodicity_a_to_b: 4.310401702234401e-09
    periodicity_b_to_a: 4.406959019931378e-09
    average_sagittal_velocity_mps: 0.49999999999999745
    average_lateral_velocity_mps: 0.30000000000000043
    average_sagittal_velocity_error_mps: 2.55351295663786e-15
    average_lateral_velocity_error_mps: 4.440892098500626e-16
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_m0_30_h_m0_10
step_cost:
  total: 4421.98751704159
  torque: 4264.629961167467
  posture: 157.35755587412308
problem_key: a65501f616fb7de4
