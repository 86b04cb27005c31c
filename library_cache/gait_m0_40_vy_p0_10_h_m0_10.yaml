problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.1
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
iterations: 18
solve_time_s: 9.321367725999153
dynamics_time_s: 2.600519153951609
cost:
  total: 4264.947886663923
  torque: 4149.1380473582685
  posture: 115.8098393056546
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7189049723032035e-06
    stance_foot_height_m: 1.7189074697498974e-06
    rod_closure_m: 1.1239087438497108e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.60970387324878e-06
    average_torso_yaw_rad: 2.443823036302065e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.639799078823471e-12
    touchdown_foot_height_m: 1.5607654058058529e-12
    impact_velocity_xy_mps: 2.1626034296673424e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.278177646530821e-13
  worst_violation: 9.60970387324878e-06
  forward_simulation:
    pelvis_deviation_m: 7.775609911467211e-06
    swing_foot_deviation_m: 7.171347281960246e-05
    forward_sim_deviation_m: 7.171347281960246e-05
    integrator_steps: 99
  forward_sim_deviation_m: 7.171347281960246e-05
  periodicity_residual: 6.813732944532802e-08
  dynamics_residual_N: 0.15968118861866998
  pair:
    periodicity_a_to_b: 2.7137632363505304e-08
    periodicity_b_to_a: 6.813732944532802e-08
    average_sagittal_velocity_mps: -0.4000000000000027
    average_lateral_velocity_mps: 0.09999999999999859
    average_sagittal_velocity_error_mps: 2.6645352591003757e-15
    average_lateral_velocity_error_mps: 1.4155343563970746e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_m0_10_h_m0_10
step_cost:
  total: 4248.009166919054
  torque: 4130.73956529963
  posture: 117.26960161942444
problem_key: 754ddf627c1de0d3
