problem:
  speed_mps: -0.4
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
iterations: 36
solve_time_s: 31.916753104000236
dynamics_time_s: 11.24434361296153
cost:
  total: 4640.128739146328
  torque: 4537.505575878722
  posture: 102.62316326760597
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.081053471215567e-06
    stance_foot_height_m: 1.5126075088925384e-06
    rod_closure_m: 2.978739477299541e-10
    friction_cone_N: 6.601261020184042e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2816296238276255e-05
    average_torso_yaw_rad: 2.993770181812603e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.026054363484264e-11
    touchdown_foot_height_m: 4.162004074714787e-12
    impact_velocity_xy_mps: 2.5643154266674628e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.6489921367556235e-12
  worst_violation: 1.2816296238276255e-05
  forward_simulation:
    pelvis_deviation_m: 2.3220269303800358e-05
    swing_foot_deviation_m: 0.00019954139190856386
    forward_sim_deviation_m: 0.00019954139190856386
    integrator_steps: 101
  forward_sim_deviation_m: 0.00019954139190856386
  periodicity_residual: 7.256484439999156e-07
  dynamics_residual_N: 0.27276923434561695
  pair:
    periodicity_a_to_b: 5.744379905081587e-08
    periodicity_b_to_a: 7.256484439999156e-07
    average_sagittal_velocity_mps: -0.3999999999999998
    average_lateral_velocity_mps: -0.20000000000000023
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_20_h_p0_10
step_cost:
  total: 4573.038412323085
  torque: 4473.75739961525
  posture: 99.28101270783523
problem_key: a53968b8f80f94b9
