problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.2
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
iterations: 8
solve_time_s: 7.177955017003114
dynamics_time_s: 1.8951826409975183
cost:
  total: 4289.170355541019
  torque: 4208.270574038268
  posture: 80.8997815027511
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 5.013387831639959e-06
    stance_foot_height_m: 1.3716944235672712e-06
    rod_closure_m: 1.6680878900388052e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.40435234107873e-06
    average_torso_yaw_rad: 3.318775963445067e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.645083774237073e-11
    touchdown_foot_height_m: 4.79439404843518e-12
    impact_velocity_xy_mps: 6.7275178483594544e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.340172748447003e-13
  worst_violation: 9.40435234107873e-06
  forward_simulation:
    pelvis_deviation_m: 1.5279955034518076e-05
    swing_foot_deviation_m: 0.00010219042612717689
    forward_sim_deviation_m: 0.00010219042612717689
    integrator_steps: 101
  forward_sim_deviation_m: 0.00010219042612717689
  periodicity_residual: 1.769263380246855e-08
  dynamics_residual_N: 0.347475812417791
  pair:
    periodicity_a_to_b: 1.769263380246855e-08
    periodicity_b_to_a: 1.4951321292144826e-08
    average_sagittal_velocity_mps: 0.20000000000000073
    average_lateral_velocity_mps: -0.2000000000000001
    average_sagittal_velocity_error_mps: 7.216449660063518e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_20_h_p0_05
step_cost:
  total: 4200.540806496375
  torque: 4120.593475489618
  posture: 79.94733100675727
problem_key: 661f74f2eec58685
