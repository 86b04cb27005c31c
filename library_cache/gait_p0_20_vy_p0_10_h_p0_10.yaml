problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.1
  step_height_m: 0.1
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
iterations: 9
solve_time_s: 6.6787815499992575
dynamics_time_s: 1.876750242037815
cost:
  total: 4624.526543212221
  torque: 4544.8841548260125
  posture: 79.64238838620943
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.9662339332547916e-06
    stance_foot_height_m: 1.3986249755570945e-06
    rod_closure_m: 2.801791021411759e-10
    friction_cone_N: 3.3066850660047644e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2018826582362565e-05
    average_torso_yaw_rad: 3.577522154289258e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.385955044165447e-10
    touchdown_foot_height_m: 2.286776323856543e-11
    impact_velocity_xy_mps: 1.4269389489451889e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.0408119638659628e-12
  worst_violation: 1.2018826582362565e-05
  forward_simulation:
    pelvis_deviation_m: 1.6744993576101003e-05
    swing_foot_deviation_m: 0.00010625624809986915
    forward_sim_deviation_m: 0.00010625624809986915
    integrator_steps: 101
  forward_sim_deviation_m: 0.00010625624809986915
  periodicity_residual: 1.6885567388769118e-08
  dynamics_residual_N: 0.3055457319841981
  pair:
    periodicity_a_to_b: 1.669320459640744e-08
    periodicity_b_to_a: 1.6885567388769118e-08
    average_sagittal_velocity_mps: 0.20000000000000107
    average_lateral_velocity_mps: 0.10000000000000003
    average_sagittal_velocity_error_mps: 1.0547118733938987e-15
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_m0_10_h_p0_10
step_cost:
  total: 4659.232771953186
  torque: 4579.257556206159
  posture: 79.9752157470265
problem_key: 895ddddf58846e5f
