problem:
  speed_mps: 0.2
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
solve_time_s: 2.484377066997695
dynamics_time_s: 0.5846580360303051
cost:
  total: 4290.248235765082
  torque: 4180.007205870559
  posture: 110.24102989452365
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.272844700425331e-08
    stance_foot_height_m: 5.8908673106206066e-08
    rod_closure_m: 4.752143123454289e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.384282166886233e-08
    average_torso_yaw_rad: 2.4787379424110476e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4552339254554238e-12
    touchdown_foot_height_m: 2.6206259384764508e-12
    impact_velocity_xy_mps: 1.8178563689075222e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2789769243681803e-13
  worst_violation: 2.4787379424110476e-07
  forward_simulation:
    pelvis_deviation_m: 9.521209634600757e-08
    swing_foot_deviation_m: 1.6671210833671276e-06
    forward_sim_deviation_m: 1.6671210833671276e-06
    integrator_steps: 112
  forward_sim_deviation_m: 1.6671210833671276e-06
  periodicity_residual: 4.326168645540918e-09
  dynamics_residual_N: 0.027746155430250496
  pair:
    periodicity_a_to_b: 4.171266776431537e-09
    periodicity_b_to_a: 4.326168645540918e-09
    average_sagittal_velocity_mps: 0.20000000000000007
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_30_h_m0_05
step_cost:
  total: 4132.613923997741
  torque: 4023.5386934570397
  posture: 109.07523054070133
problem_key: 47ecbf357ac3120b
