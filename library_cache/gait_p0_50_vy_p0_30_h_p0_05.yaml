problem:
  speed_mps: 0.5
  lateral_speed_mps: 0.3
  step_height_m: 0.05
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
iterations: 10
solve_time_s: 2.6730328659905354
dynamics_time_s: 0.7153693121072138
cost:
  total: 4353.099921443317
  torque: 4205.005143589031
  posture: 148.09477785428527
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 6.017797042068285e-06
    stance_foot_height_m: 1.143757106927823e-06
    rod_closure_m: 1.6310752748438517e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2009444018081581e-05
    average_torso_yaw_rad: 3.633701936003528e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.2358605118793916e-11
    touchdown_foot_height_m: 1.1077479211696328e-11
    impact_velocity_xy_mps: 1.0006617756630476e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.652322805829499e-12
  worst_violation: 1.2009444018081581e-05
  forward_simulation:
    pelvis_deviation_m: 1.0702942962195312e-05
    swing_foot_deviation_m: 0.00017723698520869002
    forward_sim_deviation_m: 0.00017723698520869002
    integrator_steps: 100
  forward_sim_deviation_m: 0.00017723698520869002
  periodicity_residual: 2.974972401759146e-08
  dynamics_residual_N: 0.49893498483780974
  pair:
    periodicity_a_to_b: 1.7568921428789963e-08
    periodicity_b_to_a: 2.974972401759146e-08
    average_sagittal_velocity_mps: 0.4999999999999763
    average_lateral_velocity_mps: 0.3000000000000043
    average_sagittal_velocity_error_mps: 2.3703261575747092e-14
    average_lateral_velocity_error_mps: 4.3298697960381105e-15
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_m0_30_h_p0_05
step_cost:
  total: 4421.596866737238
  torque: 4276.2704989104805
  posture: 145.32636782675763
problem_key: 6e178cbfc822d6f8
