problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.3
  step_height_m: 0.0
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
iterations: 13
solve_time_s: 9.680394738003088
dynamics_time_s: 3.0540588459771243
cost:
  total: 4276.813018512294
  torque: 4102.542040861281
  posture: 174.27097765101297
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.124098411799725e-06
    stance_foot_height_m: 1.3469255710218953e-06
    rod_closure_m: 1.6389789525561582e-10
    friction_cone_N: 1.5080658386384142e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.500880578306247e-06
    average_torso_yaw_rad: 6.341950321169833e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.114225178538675e-10
    touchdown_foot_height_m: 2.3160438844538334e-11
    impact_velocity_xy_mps: 1.533235552951019e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5170087408478139e-12
  worst_violation: 9.500880578306247e-06
  forward_simulation:
    pelvis_deviation_m: 8.08885530838394e-06
    swing_foot_deviation_m: 2.9487318932604096e-05
    forward_sim_deviation_m: 2.9487318932604096e-05
    integrator_steps: 102
  forward_sim_deviation_m: 2.9487318932604096e-05
  periodicity_residual: 2.8281651687223075e-08
  dynamics_residual_N: 0.6764009803771209
  pair:
    periodicity_a_to_b: 2.016642497437715e-08
    periodicity_b_to_a: 2.8281651687223075e-08
    average_sagittal_velocity_mps: 0.9999999999999993
    average_lateral_velocity_mps: 0.3000000000000007
    average_sagittal_velocity_error_mps: 6.661338147750939e-16
    average_lateral_velocity_error_mps: 7.216449660063518e-16
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_30
step_cost:
  total: 4308.639271597412
  torque: 4138.173445613514
  posture: 170.46582598389764
problem_key: fb253f390453f6c7
