problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.3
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
iterations: 9
solve_time_s: 2.18014542900346
dynamics_time_s: 0.5126579110292369
cost:
  total: 4414.038865176628
  torque: 4304.720351268716
  posture: 109.31851390791331
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.314756302918447e-08
    stance_foot_height_m: 6.676257325449741e-08
    rod_closure_m: 5.613876030707843e-11
    friction_cone_N: 5.011430930932787e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1590246556433985e-07
    average_torso_yaw_rad: 3.572501431167068e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4952789171899953e-10
    touchdown_foot_height_m: 1.483055345197215e-11
    impact_velocity_xy_mps: 2.8932087980807278e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5565326805244695e-13
  worst_violation: 3.572501431167068e-07
  forward_simulation:
    pelvis_deviation_m: 1.078220772694027e-07
    swing_foot_deviation_m: 2.8612542958424682e-06
    forward_sim_deviation_m: 2.8612542958424682e-06
    integrator_steps: 113
  forward_sim_deviation_m: 2.8612542958424682e-06
  periodicity_residual: 4.047252533112555e-09
  dynamics_residual_N: 0.04065560367383014
  pair:
    periodicity_a_to_b: 4.047252533112555e-09
    periodicity_b_to_a: 3.928673386610626e-09
    average_sagittal_velocity_mps: 0.20000000000000012
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_30_h_p0_05
step_cost:
  total: 4581.577899349652
  torque: 4469.623356857622
  posture: 111.95454249203048
problem_key: dbe96ab508a8c8f3
