problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.3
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
iterations: 19
solve_time_s: 4.947454064997146
dynamics_time_s: 1.1302968920281273
cost:
  total: 4113.639478335612
  torque: 3942.947080073136
  posture: 170.69239826247622
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.27058165690086e-07
    stance_foot_height_m: 1.2705828278392062e-07
    rod_closure_m: 7.696143722313309e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.2509319763917685e-07
    average_torso_yaw_rad: 2.013788170018762e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.8561621396022285e-12
    touchdown_foot_height_m: 1.0841119668647536e-12
    impact_velocity_xy_mps: 6.9669339741729175e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.440892098500626e-16
  worst_violation: 2.2509319763917685e-07
  forward_simulation:
    pelvis_deviation_m: 1.4380952133153311e-07
    swing_foot_deviation_m: 2.5949113181594117e-06
    forward_sim_deviation_m: 2.5949113181594117e-06
    integrator_steps: 97
  forward_sim_deviation_m: 2.5949113181594117e-06
  periodicity_residual: 4.233595085612052e-09
  dynamics_residual_N: 0.2716093001422646
  pair:
    periodicity_a_to_b: 4.233595085612052e-09
    periodicity_b_to_a: 3.804727990996959e-09
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_30
step_cost:
  total: 4085.8232311106167
  torque: 3920.0438097269052
  posture: 165.7794213837115
problem_key: d4c6ed0c06868b3b
