problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.2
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
iterations: 9
solve_time_s: 6.426994239001942
dynamics_time_s: 1.943598267978814
cost:
  total: 4446.69135861591
  torque: 4361.3961679106305
  posture: 85.29519070527908
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0496286265020425e-06
    stance_foot_height_m: 1.1890740966788438e-06
    rod_closure_m: 1.1039769098886154e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.498766666984493e-06
    average_torso_yaw_rad: 2.6020288351052967e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.2141612140438557e-11
    touchdown_foot_height_m: 2.07556194453673e-12
    impact_velocity_xy_mps: 3.0317007584934608e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.3306690738754696e-15
  worst_violation: 7.498766666984493e-06
  forward_simulation:
    pelvis_deviation_m: 7.528137637839003e-06
    swing_foot_deviation_m: 7.799949584522494e-05
    forward_sim_deviation_m: 7.799949584522494e-05
    integrator_steps: 99
  forward_sim_deviation_m: 7.799949584522494e-05
  periodicity_residual: 1.699204474348015e-08
  dynamics_residual_N: 0.15332941772675568
  pair:
    periodicity_a_to_b: 1.3763801751109916e-08
    periodicity_b_to_a: 1.699204474348015e-08
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_20_h_m0_10
step_cost:
  total: 4356.512264701118
  torque: 4273.383610257206
  posture: 83.12865444391181
problem_key: c5ab39999b21cfab
