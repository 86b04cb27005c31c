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
    exact_mu_init: 0.0001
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
iterations: 22
solve_time_s: 8.270336288999715
dynamics_time_s: 4.602472588003366
cost:
  total: 3734.8894346545694
  torque: 3611.4879735462514
  posture: 123.40146110831789
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.313375493008917e-05
    stance_foot_height_m: 8.735699586225054e-06
    rod_closure_m: 3.8253489265116514e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.1746909074582543e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.046600083168529e-05
    average_torso_yaw_rad: 5.711689143091808e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.64393665682794e-12
    touchdown_foot_height_m: 3.840136542088146e-12
    impact_velocity_xy_mps: 3.9630042476812566e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 6.5503158452884236e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.667954828756592e-12
  worst_violation: 8.046600083168529e-05
  forward_simulation:
    pelvis_deviation_m: 9.283930196725194e-05
    swing_foot_deviation_m: 0.0024379295837195264
    forward_sim_deviation_m: 0.0024379295837195264
    integrator_steps: 162
  forward_sim_deviation_m: 0.0024379295837195264
  periodicity_residual: 3.5295411038305247e-10
  dynamics_residual_N: 2.7833911282917594
initial_guess: warm-primal-dual
problem_key: 06a4c4f2319d2617
