problem:
  speed_mps: 0.5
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
iterations: 22
solve_time_s: 3.1376221460000124
dynamics_time_s: 0.6000843830006488
cost:
  total: 3586.6910204643427
  torque: 3467.7153697463023
  posture: 118.97565071804047
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1197477087859786e-05
    stance_foot_height_m: 5.48717935604931e-06
    rod_closure_m: 2.886654248968057e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.793083179714051e-06
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.526041167565504e-05
    average_torso_yaw_rad: 4.6225428084259446e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.0298002864217764e-13
    touchdown_foot_height_m: 2.641789564883368e-12
    impact_velocity_xy_mps: 9.274425671890185e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.2383428444072706e-11
  worst_violation: 6.526041167565504e-05
  forward_simulation:
    pelvis_deviation_m: 8.722863249088527e-05
    swing_foot_deviation_m: 0.001808892251209942
    forward_sim_deviation_m: 0.001808892251209942
    integrator_steps: 203
  forward_sim_deviation_m: 0.001808892251209942
  periodicity_residual: 2.8426550002791373e-10
  dynamics_residual_N: 1.5972425110461472
initial_guess: warm-primal-dual
problem_key: ca031f220737231d
