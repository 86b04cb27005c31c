problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.2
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
iterations: 9
solve_time_s: 6.1379095330048585
dynamics_time_s: 1.6882718780107098
cost:
  total: 4686.823544116285
  torque: 4602.130726125393
  posture: 84.69281799089296
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.317746219797969e-06
    stance_foot_height_m: 1.3863444413217407e-06
    rod_closure_m: 2.550776256882159e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1945177571341815e-05
    average_torso_yaw_rad: 3.6679766414951786e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.786517771394532e-11
    touchdown_foot_height_m: 9.872574979752358e-12
    impact_velocity_xy_mps: 4.556643951048045e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.531930386519889e-13
  worst_violation: 1.1945177571341815e-05
  forward_simulation:
    pelvis_deviation_m: 2.1353165225746964e-05
    swing_foot_deviation_m: 0.00017733325070494926
    forward_sim_deviation_m: 0.00017733325070494926
    integrator_steps: 101
  forward_sim_deviation_m: 0.00017733325070494926
  periodicity_residual: 2.1557737373001373e-08
  dynamics_residual_N: 0.21735482196787714
  pair:
    periodicity_a_to_b: 2.0128418487530553e-08
    periodicity_b_to_a: 2.1557737373001373e-08
    average_sagittal_velocity_mps: -0.20000000000000095
    average_lateral_velocity_mps: -0.1999999999999999
    average_sagittal_velocity_error_mps: 9.43689570931383e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_p0_20_h_p0_10
step_cost:
  total: 4599.187271477658
  torque: 4514.977790367013
  posture: 84.20948111064551
problem_key: 2cc6b60258bd0035
