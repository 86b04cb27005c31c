problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.3
  step_height_m: -0.1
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
solve_time_s: 4.022495348996017
dynamics_time_s: 0.9830395070021041
cost:
  total: 4683.424499762467
  torque: 4503.80085960557
  posture: 179.62364015689786
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5542056180928299e-07
    stance_foot_height_m: 1.3877517736349265e-07
    rod_closure_m: 1.1575029823518435e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1626397108019823e-07
    average_torso_yaw_rad: 3.8229128898636423e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.774349932776405e-12
    touchdown_foot_height_m: 1.1872169913829111e-12
    impact_velocity_xy_mps: 1.3500535325089436e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.04121180963557e-14
  worst_violation: 3.8229128898636423e-07
  forward_simulation:
    pelvis_deviation_m: 5.602731198737512e-07
    swing_foot_deviation_m: 5.145586988459396e-06
    forward_sim_deviation_m: 5.145586988459396e-06
    integrator_steps: 104
  forward_sim_deviation_m: 5.145586988459396e-06
  periodicity_residual: 4.533543984663879e-09
  dynamics_residual_N: 0.14414314583651056
  pair:
    periodicity_a_to_b: 4.513842410958091e-09
    periodicity_b_to_a: 4.533543984663879e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_30_h_m0_10
step_cost:
  total: 4598.323222242533
  torque: 4426.46980693952
  posture: 171.8534153030134
problem_key: 31a08b3ab0a60185
