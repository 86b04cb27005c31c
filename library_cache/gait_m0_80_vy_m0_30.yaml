problem:
  speed_mps: -0.8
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
iterations: 16
solve_time_s: 8.222049773001345
dynamics_time_s: 1.9630850960384123
cost:
  total: 3955.673774116937
  torque: 3786.826115093905
  posture: 168.84765902303164
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.271293435661791e-07
    stance_foot_height_m: 1.0726977150987693e-07
    rod_closure_m: 5.8194338237171905e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.174351278115735e-07
    average_torso_yaw_rad: 4.4164749940728623e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3379495027903634e-13
    touchdown_foot_height_m: 8.632677905850983e-13
    impact_velocity_xy_mps: 5.872618363822468e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.218847493575595e-14
  worst_violation: 4.4164749940728623e-07
  forward_simulation:
    pelvis_deviation_m: 3.8456154453181216e-07
    swing_foot_deviation_m: 3.8135025415727385e-06
    forward_sim_deviation_m: 3.8135025415727385e-06
    integrator_steps: 100
  forward_sim_deviation_m: 3.8135025415727385e-06
  periodicity_residual: 4.2124015942057724e-09
  dynamics_residual_N: 0.16360388797106395
  pair:
    periodicity_a_to_b: 4.2124015942057724e-09
    periodicity_b_to_a: 3.819257743398197e-09
    average_sagittal_velocity_mps: -0.8000000000000003
    average_lateral_velocity_mps: -0.2999999999999999
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_30
step_cost:
  total: 3892.2575344648003
  torque: 3728.1279041818243
  posture: 164.12963028297614
problem_key: 80d9483e46ca1a9c
