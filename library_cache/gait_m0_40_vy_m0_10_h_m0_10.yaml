problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.1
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
solve_time_s: 8.254768280996359
dynamics_time_s: 2.2595170510176104
cost:
  total: 4264.947886697416
  torque: 4149.138047405883
  posture: 115.80983929153258
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.080704753174012e-06
    stance_foot_height_m: 1.5898936250730022e-06
    rod_closure_m: 1.202864474691978e-10
    friction_cone_N: 7.161917972791014e-10
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.064859651320347e-06
    average_torso_yaw_rad: 2.426091527815092e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.221879388398341e-11
    touchdown_foot_height_m: 3.100492085295059e-12
    impact_velocity_xy_mps: 3.5419667199221294e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.130651541980114e-13
  worst_violation: 9.064859651320347e-06
  forward_simulation:
    pelvis_deviation_m: 9.36663268015755e-06
    swing_foot_deviation_m: 7.79810941835353e-05
    forward_sim_deviation_m: 7.79810941835353e-05
    integrator_steps: 99
  forward_sim_deviation_m: 7.79810941835353e-05
  periodicity_residual: 6.813701924901494e-08
  dynamics_residual_N: 0.17674829434498207
  pair:
    periodicity_a_to_b: 6.813701924901494e-08
    periodicity_b_to_a: 2.713762320416535e-08
    average_sagittal_velocity_mps: -0.40000000000000274
    average_lateral_velocity_mps: -0.09999999999999859
    average_sagittal_velocity_error_mps: 2.7200464103316335e-15
    average_lateral_velocity_error_mps: 1.4155343563970746e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_p0_10_h_m0_10
step_cost:
  total: 4281.886606799613
  torque: 4167.536529837832
  posture: 114.35007696178143
problem_key: 52f49666b8a9947d
