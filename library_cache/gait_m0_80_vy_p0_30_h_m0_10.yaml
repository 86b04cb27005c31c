problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.3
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
iterations: 22
solve_time_s: 14.090324924000015
dynamics_time_s: 3.41691974211426
cost:
  total: 4477.448111200873
  torque: 4292.923529153544
  posture: 184.52458204732915
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.550503276881443e-07
    stance_foot_height_m: 1.3650133713627444e-07
    rod_closure_m: 9.038458870236354e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.340330203110467e-07
    average_torso_yaw_rad: 4.2381085126573514e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.418379862933122e-14
    touchdown_foot_height_m: 1.108696467966297e-13
    impact_velocity_xy_mps: 8.565008077776604e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-16
  worst_violation: 4.2381085126573514e-07
  forward_simulation:
    pelvis_deviation_m: 2.0163789895489812e-07
    swing_foot_deviation_m: 1.9262282856541926e-06
    forward_sim_deviation_m: 1.9262282856541926e-06
    integrator_steps: 104
  forward_sim_deviation_m: 1.9262282856541926e-06
  periodicity_residual: 3.953522176303181e-09
  dynamics_residual_N: 0.06973265478433177
  pair:
    periodicity_a_to_b: 3.546625104711154e-09
    periodicity_b_to_a: 3.953522176303181e-09
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_30_h_m0_10
step_cost:
  total: 4434.833533434295
  torque: 4249.466206755742
  posture: 185.3673266785525
problem_key: c080beee4b8f26d9
