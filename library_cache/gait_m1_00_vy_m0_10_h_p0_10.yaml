problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.1
  step_height_m: 0.1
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
iterations: 13
solve_time_s: 7.105647111005965
dynamics_time_s: 1.8258109290254652
cost:
  total: 4896.09809309882
  torque: 4761.470426899475
  posture: 134.62766619934487
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5573365312604448e-07
    stance_foot_height_m: 1.3746415907650578e-07
    rod_closure_m: 1.81055281878173e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.8206110708543619e-07
    average_torso_yaw_rad: 2.1538133776369088e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.045505842500066e-11
    touchdown_foot_height_m: 4.437672451729213e-12
    impact_velocity_xy_mps: 1.1380486830692149e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1546319456101628e-14
  worst_violation: 2.1538133776369088e-07
  forward_simulation:
    pelvis_deviation_m: 2.596964235414448e-07
    swing_foot_deviation_m: 6.657151053325313e-06
    forward_sim_deviation_m: 6.657151053325313e-06
    integrator_steps: 102
  forward_sim_deviation_m: 6.657151053325313e-06
  periodicity_residual: 4.010265231002563e-09
  dynamics_residual_N: 0.13624857234909094
  pair:
    periodicity_a_to_b: 4.010265231002563e-09
    periodicity_b_to_a: 3.915615276461892e-09
    average_sagittal_velocity_mps: -1.0000000000000002
    average_lateral_velocity_mps: -0.09999999999999991
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 9.71445146547012e-17
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_p0_10_h_p0_10
step_cost:
  total: 4864.2806358158105
  torque: 4732.4501638395905
  posture: 131.8304719762196
problem_key: 45d7edde229ba404
