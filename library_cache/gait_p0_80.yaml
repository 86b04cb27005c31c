problem:
  speed_mps: 0.8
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
iterations: 67
solve_time_s: 9.162419266999677
dynamics_time_s: 1.8855173550000472
cost:
  total: 3785.2019687053676
  torque: 3659.4672087018885
  posture: 125.73476000347908
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2957755176817853e-05
    stance_foot_height_m: 8.857576684000168e-06
    rod_closure_m: 3.803802828272751e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.382323814697048e-05
    average_torso_yaw_rad: 5.101436885445766e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.5317720456116904e-11
    touchdown_foot_height_m: 2.4020022082460457e-12
    impact_velocity_xy_mps: 7.686886197011411e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.7763568394002505e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 4.4853010194856324e-13
  worst_violation: 6.382323814697048e-05
  forward_simulation:
    pelvis_deviation_m: 5.9961236071897766e-05
    swing_foot_deviation_m: 0.0016898149723078894
    forward_sim_deviation_m: 0.0016898149723078894
    integrator_steps: 193
  forward_sim_deviation_m: 0.0016898149723078894
  periodicity_residual: 7.264500112569294e-11
  dynamics_residual_N: 2.1717792249893364
initial_guess: warm-primal-dual
problem_key: a5b8731067c660b2
