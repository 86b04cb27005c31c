problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.0
  step_height_m: 0.0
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
iterations: 78
solve_time_s: 10.263600233993202
dynamics_time_s: 3.2131704739731504
cost:
  total: 3694.4014958569655
  torque: 3624.128152201423
  posture: 70.27334365554289
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9980222621257537e-06
    stance_foot_height_m: 3.1213830721521507e-07
    rod_closure_m: 1.2726442122357184e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.890315466947363e-06
    average_torso_yaw_rad: 2.544266581239933e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.1191728552726674e-11
    touchdown_foot_height_m: 3.1406890976803936e-12
    impact_velocity_xy_mps: 4.241782272651484e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 6.938893903907228e-17
    unit_quaternion: 5.526690216584029e-13
  worst_violation: 8.890315466947363e-06
  forward_simulation:
    pelvis_deviation_m: 9.94677195967653e-06
    swing_foot_deviation_m: 5.854125048259858e-05
    forward_sim_deviation_m: 5.854125048259858e-05
    integrator_steps: 100
  forward_sim_deviation_m: 5.854125048259858e-05
  periodicity_residual: 1.7413352315642783e-08
  dynamics_residual_N: 0.16550886991561864
initial_guess: cold, touchdown-only first
problem_key: df2d6b0d5b47ca34
