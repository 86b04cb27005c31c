problem:
  speed_mps: 0.4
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
iterations: 32
solve_time_s: 4.164165491999938
dynamics_time_s: 0.8281044359960106
cost:
  total: 3546.974441698334
  torque: 3432.459057235506
  posture: 114.51538446282805
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0618301208867309e-05
    stance_foot_height_m: 4.5185522964119595e-06
    rod_closure_m: 2.6017155096980105e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 7.427647623903244e-07
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.57373877512639e-05
    average_torso_yaw_rad: 4.3213040749998273e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.7279767902715563e-12
    touchdown_foot_height_m: 1.4334228248813474e-12
    impact_velocity_xy_mps: 1.2936511410710505e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 5.551115123125783e-17
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 6.6908700802059684e-12
  worst_violation: 6.57373877512639e-05
  forward_simulation:
    pelvis_deviation_m: 0.00010144468453087481
    swing_foot_deviation_m: 0.0018528508860746582
    forward_sim_deviation_m: 0.0018528508860746582
    integrator_steps: 208
  forward_sim_deviation_m: 0.0018528508860746582
  periodicity_residual: 1.3158718559225235e-10
  dynamics_residual_N: 1.484881382066078
initial_guess: warm-primal-dual
problem_key: 9f8d494488c2ec59
