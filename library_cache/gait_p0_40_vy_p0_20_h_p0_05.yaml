problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.2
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
iterations: 15
solve_time_s: 5.2178299439983675
dynamics_time_s: 1.2830275109809008
cost:
  total: 4256.019054691608
  torque: 4154.834283953196
  posture: 101.1847707384118
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2251678901953333e-07
    stance_foot_height_m: 8.488340619977608e-08
    rod_closure_m: 7.353495590223247e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.9771943208021757e-07
    average_torso_yaw_rad: 3.131638669337435e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.9437276125621325e-12
    touchdown_foot_height_m: 3.693018113537505e-13
    impact_velocity_xy_mps: 1.7059179020567292e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.261657858885883e-14
  worst_violation: 3.131638669337435e-07
  forward_simulation:
    pelvis_deviation_m: 6.847247798891475e-07
    swing_foot_deviation_m: 9.322222065041782e-06
    forward_sim_deviation_m: 9.322222065041782e-06
    integrator_steps: 104
  forward_sim_deviation_m: 9.322222065041782e-06
  periodicity_residual: 3.961421857212599e-09
  dynamics_residual_N: 0.07456388420934701
  pair:
    periodicity_a_to_b: 3.961421857212599e-09
    periodicity_b_to_a: 3.904753631545077e-09
    average_sagittal_velocity_mps: 0.40000000000000063
    average_lateral_velocity_mps: 0.19999999999999996
    average_sagittal_velocity_error_mps: 6.106226635438361e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_20_h_p0_05
step_cost:
  total: 4306.851216243431
  torque: 4206.306071862628
  posture: 100.5451443808023
problem_key: 2442a4f52943a941
