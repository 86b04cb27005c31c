problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.1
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
solve_time_s: 10.162523510000028
dynamics_time_s: 3.0349249439823325
cost:
  total: 5060.021141073836
  torque: 4907.41066907278
  posture: 152.6104720010562
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.936731737998577e-06
    stance_foot_height_m: 2.1877248398485816e-06
    rod_closure_m: 3.379356794397381e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2978280997179633e-05
    average_torso_yaw_rad: 6.665340652198606e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.156144501806805e-11
    touchdown_foot_height_m: 3.2056302057270614e-12
    impact_velocity_xy_mps: 6.604083599426325e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.327471962526033e-15
  worst_violation: 1.2978280997179633e-05
  forward_simulation:
    pelvis_deviation_m: 1.3368938906425206e-05
    swing_foot_deviation_m: 5.2248311759479294e-05
    forward_sim_deviation_m: 5.2248311759479294e-05
    integrator_steps: 103
  forward_sim_deviation_m: 5.2248311759479294e-05
  periodicity_residual: 2.1735615085560767e-08
  dynamics_residual_N: 0.6255479447659802
  pair:
    periodicity_a_to_b: 1.986568598510985e-08
    periodicity_b_to_a: 2.1735615085560767e-08
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: 0.10000000000000003
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_m0_10_h_p0_10
step_cost:
  total: 5069.8086437267975
  torque: 4919.36978756133
  posture: 150.4388561654681
problem_key: 5eaf934336ee449e
