problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.3
  step_height_m: 0.1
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
iterations: 19
solve_time_s: 5.58383861999755
dynamics_time_s: 1.5217152340119355
cost:
  total: 4783.913693473396
  torque: 4667.042227934013
  posture: 116.87146553938379
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.200729924301431e-08
    stance_foot_height_m: 7.624991296695249e-08
    rod_closure_m: 1.0118372806289244e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 5.6503603247673754e-08
    average_torso_yaw_rad: 3.755970276182567e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.145488470536463e-11
    touchdown_foot_height_m: 1.934508109258104e-12
    impact_velocity_xy_mps: 6.690544646081875e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7534862450929722e-12
  worst_violation: 3.755970276182567e-07
  forward_simulation:
    pelvis_deviation_m: 1.982756481677218e-07
    swing_foot_deviation_m: 3.65683596361926e-06
    forward_sim_deviation_m: 3.65683596361926e-06
    integrator_steps: 113
  forward_sim_deviation_m: 3.65683596361926e-06
  periodicity_residual: 4.02462418946925e-09
  dynamics_residual_N: 0.08908522931113794
  pair:
    periodicity_a_to_b: 3.6371059497497527e-09
    periodicity_b_to_a: 4.02462418946925e-09
    average_sagittal_velocity_mps: 0.4000000000000013
    average_lateral_velocity_mps: -0.30000000000000004
    average_sagittal_velocity_error_mps: 1.27675647831893e-15
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_30_h_p0_10
step_cost:
  total: 4670.056625095402
  torque: 4554.417071983311
  posture: 115.63955311209081
problem_key: efecc32abe2ea939
