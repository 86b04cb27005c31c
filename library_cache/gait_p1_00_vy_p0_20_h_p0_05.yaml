problem:
  speed_mps: 1.0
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
solve_time_s: 4.705130027999985
dynamics_time_s: 1.0848404690041207
cost:
  total: 4648.658129450312
  torque: 4486.207472987799
  posture: 162.45065646251373
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7028680674574526e-07
    stance_foot_height_m: 1.702867498953875e-07
    rod_closure_m: 1.0846235021233497e-10
    friction_cone_N: 3.264992307616764e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.2222662185228783e-07
    average_torso_yaw_rad: 5.751932656214431e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0494330057866252e-12
    touchdown_foot_height_m: 1.6742857100737751e-13
    impact_velocity_xy_mps: 1.5890622585140735e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0436096431476471e-14
  worst_violation: 5.751932656214431e-07
  forward_simulation:
    pelvis_deviation_m: 9.345087625508918e-07
    swing_foot_deviation_m: 1.2370099825303787e-05
    forward_sim_deviation_m: 1.2370099825303787e-05
    integrator_steps: 99
  forward_sim_deviation_m: 1.2370099825303787e-05
  periodicity_residual: 4.023299915445477e-09
  dynamics_residual_N: 0.36871109848832617
  pair:
    periodicity_a_to_b: 4.023299915445477e-09
    periodicity_b_to_a: 3.844106366557298e-09
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_20_h_p0_05
step_cost:
  total: 4672.290177135783
  torque: 4512.382621012576
  posture: 159.90755612320672
problem_key: e9d22289d545ba20
