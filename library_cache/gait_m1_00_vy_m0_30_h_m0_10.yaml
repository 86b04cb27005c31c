problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.3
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
solve_time_s: 4.830531908999546
dynamics_time_s: 1.2308827050001128
cost:
  total: 4612.376158759111
  torque: 4423.277704273445
  posture: 189.09845448566625
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3294278360803657e-07
    stance_foot_height_m: 1.3294506528982453e-07
    rod_closure_m: 1.1239387198713757e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.191422576450785e-07
    average_torso_yaw_rad: 1.964395846898795e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.459551417231811e-11
    touchdown_foot_height_m: 2.5927593405583593e-12
    impact_velocity_xy_mps: 1.4633579070721936e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1679546219056647e-13
  worst_violation: 2.191422576450785e-07
  forward_simulation:
    pelvis_deviation_m: 2.237137361730855e-07
    swing_foot_deviation_m: 2.742921007004269e-06
    forward_sim_deviation_m: 2.742921007004269e-06
    integrator_steps: 96
  forward_sim_deviation_m: 2.742921007004269e-06
  periodicity_residual: 4.22428181323653e-09
  dynamics_residual_N: 0.19669690425623543
  pair:
    periodicity_a_to_b: 4.22428181323653e-09
    periodicity_b_to_a: 3.742582133092753e-09
    average_sagittal_velocity_mps: -1.0000000000000007
    average_lateral_velocity_mps: -0.29999999999999993
    average_sagittal_velocity_error_mps: 6.661338147750939e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_30_h_m0_10
step_cost:
  total: 4654.627996134434
  torque: 4466.165787601064
  posture: 188.46220853337027
problem_key: d0a0119faaca90f1
