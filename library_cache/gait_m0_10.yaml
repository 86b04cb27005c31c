problem:
  speed_mps: -0.1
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
iterations: 24
solve_time_s: 6.712531191999915
dynamics_time_s: 4.134267495002405
cost:
  total: 3522.121807505078
  torque: 3458.649684279484
  posture: 63.47212322559396
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.893533882238901e-06
    stance_foot_height_m: 2.660364918423419e-06
    rod_closure_m: 2.305506896504994e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.489725725066227e-05
    average_torso_yaw_rad: 4.687610927480118e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4688799759893848e-12
    touchdown_foot_height_m: 4.3327841314777515e-13
    impact_velocity_xy_mps: 1.3577194923897196e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.636779683484747e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 4.3582915054685145e-12
  worst_violation: 8.489725725066227e-05
  forward_simulation:
    pelvis_deviation_m: 0.0002674791443352277
    swing_foot_deviation_m: 0.002939853222836419
    forward_sim_deviation_m: 0.002939853222836419
    integrator_steps: 189
  forward_sim_deviation_m: 0.002939853222836419
  periodicity_residual: 3.7758796089804036e-11
  dynamics_residual_N: 1.9421300520310218
initial_guess: warm-primal-dual
problem_key: d1373c25d95c3b73
