problem:
  speed_mps: -0.2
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
iterations: 17
solve_time_s: 10.903985917000682
dynamics_time_s: 2.8977114249719307
cost:
  total: 3727.4845602359896
  torque: 3661.101497657142
  posture: 66.38306257884784
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.728659151551298e-08
    stance_foot_height_m: 4.282922327208949e-08
    rod_closure_m: 4.100719763755478e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.944303924442614e-08
    average_torso_yaw_rad: 2.7787845053279885e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.7208863255440967e-11
    touchdown_foot_height_m: 1.8647722255238364e-12
    impact_velocity_xy_mps: 1.4304364550493665e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.8411938640383596e-12
  worst_violation: 2.7787845053279885e-07
  forward_simulation:
    pelvis_deviation_m: 8.132546782730937e-08
    swing_foot_deviation_m: 1.305122151723673e-06
    forward_sim_deviation_m: 1.305122151723673e-06
    integrator_steps: 109
  forward_sim_deviation_m: 1.305122151723673e-06
  periodicity_residual: 4.322206426099484e-09
  dynamics_residual_N: 0.03613621272813816
  pair:
    periodicity_a_to_b: 4.322206426099484e-09
    periodicity_b_to_a: 4.232893147104733e-09
    average_sagittal_velocity_mps: -0.19999999999999968
    average_lateral_velocity_mps: -0.10000000000000032
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 3.191891195797325e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_p0_10
step_cost:
  total: 3718.2106418854387
  torque: 3651.456748106192
  posture: 66.75389377924652
problem_key: ff6c3ba111dbc56e
