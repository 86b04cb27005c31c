problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.1
  step_height_m: -0.05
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
iterations: 13
solve_time_s: 7.14829133299645
dynamics_time_s: 1.589690982022148
cost:
  total: 4045.2596684949876
  torque: 3974.919263082643
  posture: 70.34040541234512
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0179556572675885e-07
    stance_foot_height_m: 6.094021386821025e-08
    rod_closure_m: 3.987510321934451e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.741070580543989e-08
    average_torso_yaw_rad: 2.3592560925921556e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.0122553643066837e-11
    touchdown_foot_height_m: 1.7735743429447837e-12
    impact_velocity_xy_mps: 1.4384821025309469e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.884981308350689e-15
  worst_violation: 2.3592560925921556e-07
  forward_simulation:
    pelvis_deviation_m: 1.1179503562704152e-07
    swing_foot_deviation_m: 1.5679604662245067e-06
    forward_sim_deviation_m: 1.5679604662245067e-06
    integrator_steps: 110
  forward_sim_deviation_m: 1.5679604662245067e-06
  periodicity_residual: 4.295065247905683e-09
  dynamics_residual_N: 0.032184310037425945
  pair:
    periodicity_a_to_b: 4.223089822286141e-09
    periodicity_b_to_a: 4.295065247905683e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.10000000000000002
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_m0_10_h_m0_05
step_cost:
  total: 4008.3566319714982
  torque: 3938.7562330607266
  posture: 69.60039891077184
problem_key: dc8ee018b1d6eebe
