problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.1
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
iterations: 13
solve_time_s: 10.242573857001844
dynamics_time_s: 3.161027450027177
cost:
  total: 3757.886204578497
  torque: 3697.294231079197
  posture: 60.59197349930041
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.880247713428873e-06
    stance_foot_height_m: 3.1057456104793824e-07
    rod_closure_m: 1.1194500881828162e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.85068727395271e-06
    average_torso_yaw_rad: 2.510510030455859e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0476824920155045e-12
    touchdown_foot_height_m: 1.446689990025618e-13
    impact_velocity_xy_mps: 5.646101641776369e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.588240815588506e-13
  worst_violation: 7.85068727395271e-06
  forward_simulation:
    pelvis_deviation_m: 1.0491665677684528e-05
    swing_foot_deviation_m: 6.810611332551988e-05
    forward_sim_deviation_m: 6.810611332551988e-05
    integrator_steps: 100
  forward_sim_deviation_m: 6.810611332551988e-05
  periodicity_residual: 1.869972710011325e-08
  dynamics_residual_N: 0.1748130859991477
  pair:
    periodicity_a_to_b: 1.5110379947280705e-08
    periodicity_b_to_a: 1.869972710011325e-08
    average_sagittal_velocity_mps: 1.214306433183765e-16
    average_lateral_velocity_mps: 0.10000000000000116
    average_sagittal_velocity_error_mps: 1.214306433183765e-16
    average_lateral_velocity_error_mps: 1.1518563880486e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_m0_10
step_cost:
  total: 3759.9371699026246
  torque: 3699.706664238545
  posture: 60.230505664079615
problem_key: ded17c9d701360b8
