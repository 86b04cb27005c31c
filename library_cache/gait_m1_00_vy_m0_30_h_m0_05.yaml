problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.3
  step_height_m: -0.05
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
iterations: 14
solve_time_s: 3.6663015310041374
dynamics_time_s: 0.8320901929910178
cost:
  total: 4348.500308360544
  torque: 4169.1873021504725
  posture: 179.31300621007176
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3546690615789947e-07
    stance_foot_height_m: 1.3546702253008913e-07
    rod_closure_m: 8.680700602781144e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.239278701186594e-07
    average_torso_yaw_rad: 2.4460150645179077e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1486950934899251e-12
    touchdown_foot_height_m: 9.35237998156424e-13
    impact_velocity_xy_mps: 8.56289691930634e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-16
  worst_violation: 2.4460150645179077e-07
  forward_simulation:
    pelvis_deviation_m: 1.8504618222858494e-07
    swing_foot_deviation_m: 2.49192004547093e-06
    forward_sim_deviation_m: 2.49192004547093e-06
    integrator_steps: 94
  forward_sim_deviation_m: 2.49192004547093e-06
  periodicity_residual: 4.149529053698586e-09
  dynamics_residual_N: 0.20847658423221738
  pair:
    periodicity_a_to_b: 4.149529053698586e-09
    periodicity_b_to_a: 3.7034316724415817e-09
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_30_h_m0_05
step_cost:
  total: 4390.540167425418
  torque: 4212.074121303632
  posture: 178.46604612178612
problem_key: aa61a4e49f77b142
