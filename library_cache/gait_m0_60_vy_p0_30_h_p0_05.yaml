problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.3
  step_height_m: 0.05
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
iterations: 17
solve_time_s: 7.312809889001073
dynamics_time_s: 1.869485965988133
cost:
  total: 4295.619189697571
  torque: 4129.707705425673
  posture: 165.91148427189762
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.489520469188932e-07
    stance_foot_height_m: 9.310352108715669e-08
    rod_closure_m: 8.006972862517614e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.145120737281243e-08
    average_torso_yaw_rad: 3.818610018571948e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3584941689586931e-11
    touchdown_foot_height_m: 1.2198506094129868e-12
    impact_velocity_xy_mps: 1.2499013542915938e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0702549957386509e-13
  worst_violation: 3.818610018571948e-07
  forward_simulation:
    pelvis_deviation_m: 1.1437779471105147e-07
    swing_foot_deviation_m: 2.965211973625036e-06
    forward_sim_deviation_m: 2.965211973625036e-06
    integrator_steps: 111
  forward_sim_deviation_m: 2.965211973625036e-06
  periodicity_residual: 4.029447886466642e-09
  dynamics_residual_N: 0.09425322350173815
  pair:
    periodicity_a_to_b: 3.7753171699961285e-09
    periodicity_b_to_a: 4.029447886466642e-09
    average_sagittal_velocity_mps: -0.5999999999999998
    average_lateral_velocity_mps: 0.2999999999999998
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_30_h_p0_05
step_cost:
  total: 4372.194267394586
  torque: 4199.39410168292
  posture: 172.8001657116655
problem_key: dfec4e6994ef52e1
