problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.2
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
iterations: 15
solve_time_s: 4.664360972994473
dynamics_time_s: 1.2143479600126739
cost:
  total: 4338.847608206469
  torque: 4182.684630575479
  posture: 156.16297763099016
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3440510742562806e-07
    stance_foot_height_m: 1.3440195961722523e-07
    rod_closure_m: 7.764200393722831e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3407461753108344e-07
    average_torso_yaw_rad: 3.79236391789611e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4673602117608205e-11
    touchdown_foot_height_m: 4.242189932668339e-12
    impact_velocity_xy_mps: 1.2194467657877794e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.100630863173137e-12
  worst_violation: 3.79236391789611e-07
  forward_simulation:
    pelvis_deviation_m: 8.992072435857317e-08
    swing_foot_deviation_m: 1.193304144640196e-06
    forward_sim_deviation_m: 1.193304144640196e-06
    integrator_steps: 105
  forward_sim_deviation_m: 1.193304144640196e-06
  periodicity_residual: 4.070083603480157e-09
  dynamics_residual_N: 0.06434324392000335
  pair:
    periodicity_a_to_b: 3.851444718705466e-09
    periodicity_b_to_a: 4.070083603480157e-09
    average_sagittal_velocity_mps: -0.6000000000000008
    average_lateral_velocity_mps: 0.19999999999999796
    average_sagittal_velocity_error_mps: 7.771561172376096e-16
    average_lateral_velocity_error_mps: 2.0539125955565396e-15
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_20_h_m0_10
step_cost:
  total: 4312.4239779142845
  torque: 4154.692905894574
  posture: 157.73107201970973
problem_key: b1342777a22fe12b
