problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.1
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
iterations: 15
solve_time_s: 11.18903128200327
dynamics_time_s: 3.5158686240029056
cost:
  total: 3765.107731851278
  torque: 3663.073216030774
  posture: 102.0345158205038
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.2694261182371056e-06
    stance_foot_height_m: 5.912128778415293e-07
    rod_closure_m: 1.448506870005417e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.722239072011824e-06
    average_torso_yaw_rad: 3.320733659101585e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.643871676495582e-11
    touchdown_foot_height_m: 2.658748221584517e-12
    impact_velocity_xy_mps: 1.76419898655078e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.483879851273741e-13
  worst_violation: 9.722239072011824e-06
  forward_simulation:
    pelvis_deviation_m: 9.154240003389349e-06
    swing_foot_deviation_m: 5.431666349255007e-05
    forward_sim_deviation_m: 5.431666349255007e-05
    integrator_steps: 100
  forward_sim_deviation_m: 5.431666349255007e-05
  periodicity_residual: 2.6381103968020625e-08
  dynamics_residual_N: 0.4300163432192008
  pair:
    periodicity_a_to_b: 2.6381103968020625e-08
    periodicity_b_to_a: 2.0865485783616577e-08
    average_sagittal_velocity_mps: 0.3999999999999991
    average_lateral_velocity_mps: -0.10000000000000009
    average_sagittal_velocity_error_mps: 9.43689570931383e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_p0_10
step_cost:
  total: 3769.493793333017
  torque: 3664.828206784958
  posture: 104.66558654805891
problem_key: 7915111ea09ea1bf
