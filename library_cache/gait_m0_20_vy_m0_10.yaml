problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.1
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
iterations: 17
solve_time_s: 8.491344349997235
dynamics_time_s: 2.4382586310239276
cost:
  total: 3732.110963395905
  torque: 3666.357298305941
  posture: 65.75366508996399
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.261410295564814e-06
    stance_foot_height_m: 3.636734843895373e-07
    rod_closure_m: 1.3810863563890052e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.139947131116574e-06
    average_torso_yaw_rad: 2.6529717602534974e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.931595137284801e-12
    touchdown_foot_height_m: 6.917522110683194e-13
    impact_velocity_xy_mps: 2.261281439874807e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1977085989656189e-12
  worst_violation: 9.139947131116574e-06
  forward_simulation:
    pelvis_deviation_m: 1.096239338875066e-05
    swing_foot_deviation_m: 8.57167953317195e-05
    forward_sim_deviation_m: 8.57167953317195e-05
    integrator_steps: 99
  forward_sim_deviation_m: 8.57167953317195e-05
  periodicity_residual: 1.8160142445378114e-08
  dynamics_residual_N: 0.15690932659922296
  pair:
    periodicity_a_to_b: 1.7038441713079777e-08
    periodicity_b_to_a: 1.8160142445378114e-08
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: -0.10000000000000026
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 2.498001805406602e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_p0_10
step_cost:
  total: 3721.407629264069
  torque: 3655.160397695103
  posture: 66.24723156896597
problem_key: 23aacfd7781e07dc
