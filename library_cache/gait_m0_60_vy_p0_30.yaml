problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.3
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
iterations: 15
solve_time_s: 5.355391891003819
dynamics_time_s: 1.2985037580001517
cost:
  total: 3846.8855680982947
  torque: 3682.997126366266
  posture: 163.8884417320288
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6135994961030686e-07
    stance_foot_height_m: 7.609148323928228e-08
    rod_closure_m: 4.4654946407263196e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.109811999260859e-08
    average_torso_yaw_rad: 3.6309154334101916e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.574514639950306e-13
    touchdown_foot_height_m: 1.1680240108447038e-13
    impact_velocity_xy_mps: 9.510688677577539e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1102230246251565e-15
  worst_violation: 3.6309154334101916e-07
  forward_simulation:
    pelvis_deviation_m: 2.998178900968445e-08
    swing_foot_deviation_m: 2.5552923942645314e-06
    forward_sim_deviation_m: 2.5552923942645314e-06
    integrator_steps: 108
  forward_sim_deviation_m: 2.5552923942645314e-06
  periodicity_residual: 4.26584828572274e-09
  dynamics_residual_N: 0.08851449322274263
  pair:
    periodicity_a_to_b: 3.920986257899273e-09
    periodicity_b_to_a: 4.26584828572274e-09
    average_sagittal_velocity_mps: -0.5999999999999998
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_30
step_cost:
  total: 3911.45137819272
  torque: 3742.680911717844
  posture: 168.7704664748759
problem_key: dc596e379b837e76
