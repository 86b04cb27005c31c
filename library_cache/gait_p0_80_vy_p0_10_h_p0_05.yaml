problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.1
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
iterations: 13
solve_time_s: 3.105454391996318
dynamics_time_s: 0.7345498469585436
cost:
  total: 4436.869069796721
  torque: 4293.582700024839
  posture: 143.28636977188222
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3883160054906085e-07
    stance_foot_height_m: 1.3883134025033383e-07
    rod_closure_m: 8.82605100116507e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.7408450474098023e-07
    average_torso_yaw_rad: 5.208175342754674e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.736018543583679e-12
    touchdown_foot_height_m: 8.376146998223533e-13
    impact_velocity_xy_mps: 1.5280189873817518e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1102230246251565e-15
  worst_violation: 5.208175342754674e-07
  forward_simulation:
    pelvis_deviation_m: 5.445872400452891e-07
    swing_foot_deviation_m: 1.0494744255194896e-05
    forward_sim_deviation_m: 1.0494744255194896e-05
    integrator_steps: 105
  forward_sim_deviation_m: 1.0494744255194896e-05
  periodicity_residual: 4.078437587651251e-09
  dynamics_residual_N: 0.1892181969412583
  pair:
    periodicity_a_to_b: 4.078437587651251e-09
    periodicity_b_to_a: 3.990942687437382e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: 0.10000000000000002
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_m0_10_h_p0_05
step_cost:
  total: 4446.533392644718
  torque: 4304.7298637178255
  posture: 141.80352892689245
problem_key: 956c73c70a5a098a
