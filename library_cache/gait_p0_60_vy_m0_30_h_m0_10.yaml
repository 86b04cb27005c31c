problem:
  speed_mps: 0.6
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
iterations: 16
solve_time_s: 4.375968872998783
dynamics_time_s: 1.0655129040314932
cost:
  total: 4551.575615001517
  torque: 4376.490023839164
  posture: 175.08559116235307
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2231487231395555e-07
    stance_foot_height_m: 9.952957085584968e-08
    rod_closure_m: 9.284251145658118e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.405859305968971e-08
    average_torso_yaw_rad: 2.969924007894739e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.504570122095589e-12
    touchdown_foot_height_m: 8.185396804805123e-13
    impact_velocity_xy_mps: 8.586770183782733e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.020605904817785e-14
  worst_violation: 2.969924007894739e-07
  forward_simulation:
    pelvis_deviation_m: 2.456341177523124e-07
    swing_foot_deviation_m: 2.0151721074744646e-06
    forward_sim_deviation_m: 2.0151721074744646e-06
    integrator_steps: 110
  forward_sim_deviation_m: 2.0151721074744646e-06
  periodicity_residual: 4.442983092545205e-09
  dynamics_residual_N: 0.1042620054804857
  pair:
    periodicity_a_to_b: 4.442983092545205e-09
    periodicity_b_to_a: 4.3728172194335e-09
    average_sagittal_velocity_mps: 0.5999999999999996
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_30_h_m0_10
step_cost:
  total: 4632.94165935819
  torque: 4449.70313908947
  posture: 183.23852026871978
problem_key: 871edb578b86cf13
