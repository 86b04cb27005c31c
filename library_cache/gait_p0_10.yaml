problem:
  speed_mps: 0.1
  step_time_s: 0.4
  num_knots: 16
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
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
    warm_start_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 20
solve_time_s: 2.587715377999757
dynamics_time_s: 0.4899309970023751
cost:
  total: 3523.4981042279965
  torque: 3457.3693098954755
  posture: 66.12879433252093
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 6.8423998591526924e-06
    stance_foot_height_m: 2.430310710559158e-06
    rod_closure_m: 1.9865098455085217e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.00866775274922e-05
    average_torso_yaw_rad: 3.4349925888212704e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.46375751267731e-11
    touchdown_foot_height_m: 4.10972644804275e-12
    impact_velocity_xy_mps: 5.962153947630666e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.7470027081099033e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 6.764144799831229e-12
  worst_violation: 7.00866775274922e-05
  forward_simulation:
    pelvis_deviation_m: 0.000159867881865731
    swing_foot_deviation_m: 0.0021506489760403542
    forward_sim_deviation_m: 0.0021506489760403542
    integrator_steps: 204
  forward_sim_deviation_m: 0.0021506489760403542
  periodicity_residual: 2.693003597897814e-10
  dynamics_residual_N: 1.1355340437500558
initial_guess: warm-primal-dual
problem_key: 85952c940a29cfb2
