problem:
  speed_mps: 1.0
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
iterations: 12
solve_time_s: 2.9819812099958654
dynamics_time_s: 0.6577100059803342
cost:
  total: 4847.776721585382
  torque: 4665.561910236231
  posture: 182.2148113491524
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.8078807451082923e-07
    stance_foot_height_m: 1.4974349565183287e-07
    rod_closure_m: 1.391791126792441e-10
    friction_cone_N: 3.2274008604609356e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1069444798548747e-07
    average_torso_yaw_rad: 4.338837745099418e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.265820378539429e-11
    touchdown_foot_height_m: 1.6537465841182097e-12
    impact_velocity_xy_mps: 2.9170885108495415e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.816324868286756e-13
  worst_violation: 4.338837745099418e-07
  forward_simulation:
    pelvis_deviation_m: 3.0595295940734174e-07
    swing_foot_deviation_m: 5.652282263154912e-06
    forward_sim_deviation_m: 5.652282263154912e-06
    integrator_steps: 100
  forward_sim_deviation_m: 5.652282263154912e-06
  periodicity_residual: 4.546023557594481e-09
  dynamics_residual_N: 0.2991485304542554
  pair:
    periodicity_a_to_b: 4.546023557594481e-09
    periodicity_b_to_a: 4.517652474334e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: 0.3000000000000001
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_30_h_m0_10
step_cost:
  total: 4759.389187860771
  torque: 4585.0166278643155
  posture: 174.37255999645583
problem_key: a408101a1ef86e9b
