problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.3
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
iterations: 10
solve_time_s: 3.6718145109989564
dynamics_time_s: 0.9803660440447857
cost:
  total: 4294.20745878894
  torque: 4179.021508901236
  posture: 115.18594988770377
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.518278656917012e-08
    stance_foot_height_m: 5.3142132111494433e-08
    rod_closure_m: 4.640721140702908e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.98253134181487e-08
    average_torso_yaw_rad: 2.8738016412150225e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0768961797912694e-11
    touchdown_foot_height_m: 1.4295023498256398e-12
    impact_velocity_xy_mps: 1.715249296763144e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.8833827526759706e-15
  worst_violation: 2.8738016412150225e-07
  forward_simulation:
    pelvis_deviation_m: 1.0858412148518446e-07
    swing_foot_deviation_m: 1.4655181080778817e-06
    forward_sim_deviation_m: 1.4655181080778817e-06
    integrator_steps: 112
  forward_sim_deviation_m: 1.4655181080778817e-06
  periodicity_residual: 4.256953345382897e-09
  dynamics_residual_N: 0.029244029757535372
  pair:
    periodicity_a_to_b: 4.043940071696284e-09
    periodicity_b_to_a: 4.256953345382897e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_30_h_m0_05
step_cost:
  total: 4124.576470053244
  torque: 4011.314097032958
  posture: 113.26237302028555
problem_key: df23a100c1b88551
