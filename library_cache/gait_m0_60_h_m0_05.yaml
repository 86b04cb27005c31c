problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.0
  step_height_m: -0.05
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
iterations: 19
solve_time_s: 3.2481794169943896
dynamics_time_s: 1.0472338160470827
cost:
  total: 4026.550874996182
  torque: 3893.665624175342
  posture: 132.88525082083984
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7124955764835637e-06
    stance_foot_height_m: 1.3971603970500124e-06
    rod_closure_m: 1.200308741289291e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.970077131247601e-06
    average_torso_yaw_rad: 4.83678257712488e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.968139322788483e-11
    touchdown_foot_height_m: 2.770561557952078e-12
    impact_velocity_xy_mps: 9.84013218130464e-13
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    unit_quaternion: 3.241851231905457e-14
  worst_violation: 9.970077131247601e-06
  forward_simulation:
    pelvis_deviation_m: 1.0619743052851073e-05
    swing_foot_deviation_m: 0.00012183687306511803
    forward_sim_deviation_m: 0.00012183687306511803
    integrator_steps: 100
  forward_sim_deviation_m: 0.00012183687306511803
  periodicity_residual: 2.6554397042355404e-08
  dynamics_residual_N: 0.28652529264211957
initial_guess: warm-primal-dual
problem_key: 9b9e80a470135ceb
