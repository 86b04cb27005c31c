problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.3
  step_height_m: 0.0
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
iterations: 17
solve_time_s: 4.130108895995363
dynamics_time_s: 1.0099116650162614
cost:
  total: 4082.5837764338257
  torque: 3911.529540832661
  posture: 171.05423560116495
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2735010329611995e-07
    stance_foot_height_m: 1.208042727796066e-07
    rod_closure_m: 5.590805596256132e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1349456933635873e-07
    average_torso_yaw_rad: 4.769353831920314e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.724835590273159e-12
    touchdown_foot_height_m: 5.332748131969822e-13
    impact_velocity_xy_mps: 1.174947848568567e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.6423307986078726e-14
  worst_violation: 4.769353831920314e-07
  forward_simulation:
    pelvis_deviation_m: 1.0553466953120941e-06
    swing_foot_deviation_m: 1.1681956274212631e-05
    forward_sim_deviation_m: 1.1681956274212631e-05
    integrator_steps: 96
  forward_sim_deviation_m: 1.1681956274212631e-05
  periodicity_residual: 4.3290078188817915e-09
  dynamics_residual_N: 0.09703743052703295
  pair:
    periodicity_a_to_b: 4.3290078188817915e-09
    periodicity_b_to_a: 4.327815883442554e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_30
step_cost:
  total: 4119.675135578004
  torque: 3951.871440053484
  posture: 167.80369552452012
problem_key: 29a526ed04b0b694
