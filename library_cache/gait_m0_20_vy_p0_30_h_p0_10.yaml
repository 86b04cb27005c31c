problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.3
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
solve_time_s: 3.8712641689999145
dynamics_time_s: 1.076311324031849
cost:
  total: 4820.998541536963
  torque: 4706.73214312228
  posture: 114.26639841468267
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.727620061121483e-06
    stance_foot_height_m: 1.3804207158740756e-06
    rod_closure_m: 3.200788523116671e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.6002157208050902e-05
    average_torso_yaw_rad: 3.748641648265369e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0933549876801893e-12
    touchdown_foot_height_m: 6.005057562319394e-13
    impact_velocity_xy_mps: 4.183081832309643e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.6645352591003757e-15
  worst_violation: 1.6002157208050902e-05
  forward_simulation:
    pelvis_deviation_m: 2.152167934089344e-05
    swing_foot_deviation_m: 0.00020333373885041904
    forward_sim_deviation_m: 0.00020333373885041904
    integrator_steps: 102
  forward_sim_deviation_m: 0.00020333373885041904
  periodicity_residual: 1.875416977270561e-08
  dynamics_residual_N: 0.20822058773911145
  pair:
    periodicity_a_to_b: 1.6823297865897757e-08
    periodicity_b_to_a: 1.875416977270561e-08
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_30_h_p0_10
step_cost:
  total: 4986.746988505882
  torque: 4871.902228602873
  posture: 114.84475990300874
problem_key: d59fc595bc3aa690
