problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.2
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
iterations: 11
solve_time_s: 7.23352736599918
dynamics_time_s: 1.9170432949977112
cost:
  total: 4698.857817239557
  torque: 4593.12693605962
  posture: 105.73088117993755
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.296331292300004e-06
    stance_foot_height_m: 1.5161931178273025e-06
    rod_closure_m: 2.6237190198230564e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0889275087348119e-05
    average_torso_yaw_rad: 4.0804494526531024e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.401493594013743e-11
    touchdown_foot_height_m: 7.495018494729777e-12
    impact_velocity_xy_mps: 1.5129682229275687e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.571721027943568e-13
  worst_violation: 1.0889275087348119e-05
  forward_simulation:
    pelvis_deviation_m: 1.7689331009983972e-05
    swing_foot_deviation_m: 0.00010768309924270525
    forward_sim_deviation_m: 0.00010768309924270525
    integrator_steps: 100
  forward_sim_deviation_m: 0.00010768309924270525
  periodicity_residual: 1.7951406139360415e-08
  dynamics_residual_N: 0.5563071925036134
  pair:
    periodicity_a_to_b: 1.7951406139360415e-08
    periodicity_b_to_a: 1.5769729522219222e-08
    average_sagittal_velocity_mps: 0.40000000000000935
    average_lateral_velocity_mps: -0.19999999999999785
    average_sagittal_velocity_error_mps: 9.325873406851315e-15
    average_lateral_velocity_error_mps: 2.1649348980190553e-15
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_20_h_p0_10
step_cost:
  total: 4643.864211363802
  torque: 4536.947264674071
  posture: 106.91694668973042
problem_key: 429daf38ed0ac79e
