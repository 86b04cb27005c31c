problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.3
  step_height_m: 0.05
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
iterations: 20
solve_time_s: 5.944382816000143
dynamics_time_s: 1.5756694059527945
cost:
  total: 4356.870450513456
  torque: 4247.445620438557
  posture: 109.42483007489855
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.194785174407631e-07
    stance_foot_height_m: 7.532209232719023e-08
    rod_closure_m: 7.621758779663423e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.849566613149208e-07
    average_torso_yaw_rad: 3.317548196313941e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.5354202754483217e-12
    touchdown_foot_height_m: 5.554931514772932e-13
    impact_velocity_xy_mps: 2.194807031431767e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.884981308350689e-15
  worst_violation: 3.317548196313941e-07
  forward_simulation:
    pelvis_deviation_m: 1.0361772030108726e-06
    swing_foot_deviation_m: 1.23276222714835e-05
    forward_sim_deviation_m: 1.23276222714835e-05
    integrator_steps: 105
  forward_sim_deviation_m: 1.23276222714835e-05
  periodicity_residual: 3.9941401297483026e-09
  dynamics_residual_N: 0.13334760520687183
  pair:
    periodicity_a_to_b: 3.9941401297483026e-09
    periodicity_b_to_a: 3.9089993464358486e-09
    average_sagittal_velocity_mps: 0.4000000000000001
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_30_h_p0_05
step_cost:
  total: 4468.375482471963
  torque: 4357.530296000268
  posture: 110.84518647169408
problem_key: 6275582ce03e9b21
