problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.1
  step_height_m: 0.0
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
iterations: 13
solve_time_s: 3.721572043999913
dynamics_time_s: 0.8145289569874876
cost:
  total: 4037.9589485262886
  torque: 3902.073932852495
  posture: 135.88501567379387
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.705896692238973e-07
    stance_foot_height_m: 1.702833693981165e-07
    rod_closure_m: 5.841505057446739e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.6821042940872777e-07
    average_torso_yaw_rad: 2.5081350916089304e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.783027353887321e-11
    touchdown_foot_height_m: 3.4650685099002487e-12
    impact_velocity_xy_mps: 1.3818047400748767e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.398081733190338e-14
  worst_violation: 2.5081350916089304e-07
  forward_simulation:
    pelvis_deviation_m: 1.321026777669277e-07
    swing_foot_deviation_m: 6.26867531241716e-07
    forward_sim_deviation_m: 6.26867531241716e-07
    integrator_steps: 99
  forward_sim_deviation_m: 6.26867531241716e-07
  periodicity_residual: 4.327424446559647e-09
  dynamics_residual_N: 0.17832794458755608
  pair:
    periodicity_a_to_b: 4.327424446559647e-09
    periodicity_b_to_a: 4.1722688082224124e-09
    average_sagittal_velocity_mps: -1.0000000000000002
    average_lateral_velocity_mps: -0.09999999999999991
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 9.71445146547012e-17
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_p0_10
step_cost:
  total: 4020.7430725012464
  torque: 3886.6088070142932
  posture: 134.13426548695293
problem_key: 7ca3e4358c6f71ed
