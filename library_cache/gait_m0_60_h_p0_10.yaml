problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.0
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
iterations: 11
solve_time_s: 1.802744041000551
dynamics_time_s: 0.5154241430063848
cost:
  total: 4638.069951754626
  torque: 4507.821916207355
  posture: 130.248035547272
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.119453223300982e-06
    stance_foot_height_m: 1.7319180462480044e-06
    rod_closure_m: 3.667574022259146e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3296799508517448e-05
    average_torso_yaw_rad: 5.314287938933083e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.233432779287735e-11
    touchdown_foot_height_m: 2.511102437097179e-12
    impact_velocity_xy_mps: 3.9619592329120934e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.3306690738754696e-16
    unit_quaternion: 6.148415110374117e-13
  worst_violation: 1.3296799508517448e-05
  forward_simulation:
    pelvis_deviation_m: 2.2271023158475602e-05
    swing_foot_deviation_m: 0.00024060225613543334
    forward_sim_deviation_m: 0.00024060225613543334
    integrator_steps: 100
  forward_sim_deviation_m: 0.00024060225613543334
  periodicity_residual: 3.0048931121129385e-08
  dynamics_residual_N: 0.3343082727355462
initial_guess: warm-primal-dual
problem_key: a7dddb6bad3bfa42
