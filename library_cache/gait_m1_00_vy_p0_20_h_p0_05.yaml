problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.2
  step_height_m: 0.05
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
iterations: 15
solve_time_s: 10.312727490003454
dynamics_time_s: 2.6267712909757392
cost:
  total: 4516.844364565228
  torque: 4368.499790902131
  posture: 148.34457366309687
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.2917016355299422e-06
    stance_foot_height_m: 2.209303915270966e-06
    rod_closure_m: 3.4287384043096836e-10
    friction_cone_N: 2.5280417336026443e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4022907222261445e-05
    average_torso_yaw_rad: 2.3084148634494941e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.175747161557382e-11
    touchdown_foot_height_m: 3.992070563008099e-12
    impact_velocity_xy_mps: 1.3022465050749332e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.2648549702353193e-14
  worst_violation: 1.4022907222261445e-05
  forward_simulation:
    pelvis_deviation_m: 2.2942564649608945e-05
    swing_foot_deviation_m: 0.00032289799235046634
    forward_sim_deviation_m: 0.00032289799235046634
    integrator_steps: 102
  forward_sim_deviation_m: 0.00032289799235046634
  periodicity_residual: 1.9384548661793843e-06
  dynamics_residual_N: 0.4186447802325226
  pair:
    periodicity_a_to_b: 1.9384548661793843e-06
    periodicity_b_to_a: 2.8792675577093974e-08
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.20000000000000012
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_20_h_p0_05
step_cost:
  total: 4573.841266783371
  torque: 4421.454802865714
  posture: 152.38646391765693
problem_key: 4c07ba134d3fe6ee
