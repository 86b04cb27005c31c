problem:
  speed_mps: 0.6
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
iterations: 15
solve_time_s: 5.13702866499807
dynamics_time_s: 1.2326791540108388
cost:
  total: 3940.2527071149552
  torque: 3775.7746365072944
  posture: 164.4780706076604
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1735432237092169e-07
    stance_foot_height_m: 5.999694246278109e-08
    rod_closure_m: 4.026923239308644e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1207340140900143e-07
    average_torso_yaw_rad: 3.4557661783118487e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.102273765786715e-13
    touchdown_foot_height_m: 8.183106969816833e-13
    impact_velocity_xy_mps: 6.4040994729452905e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.9761969838327786e-14
  worst_violation: 3.4557661783118487e-07
  forward_simulation:
    pelvis_deviation_m: 2.2581491487894737e-07
    swing_foot_deviation_m: 3.0771482200571685e-06
    forward_sim_deviation_m: 3.0771482200571685e-06
    integrator_steps: 110
  forward_sim_deviation_m: 3.0771482200571685e-06
  periodicity_residual: 4.275434006828505e-09
  dynamics_residual_N: 0.09055913038940844
  pair:
    periodicity_a_to_b: 4.275434006828505e-09
    periodicity_b_to_a: 4.2357193308362184e-09
    average_sagittal_velocity_mps: 0.5999999999999998
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_30
step_cost:
  total: 3905.7634942281593
  torque: 3737.363570573027
  posture: 168.39992365513197
problem_key: 06f42f7b17e1a385
