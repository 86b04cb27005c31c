problem:
  speed_mps: -0.4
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
solve_time_s: 3.303306586999952
dynamics_time_s: 0.6308376609963489
cost:
  total: 3534.0801233898596
  torque: 3421.6260405959683
  posture: 112.4540827938911
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6880273023919812e-05
    stance_foot_height_m: 5.332450754846896e-06
    rod_closure_m: 3.5917424590081737e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.072201923483809e-05
    average_torso_yaw_rad: 8.206714477112425e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.631160559453015e-14
    touchdown_foot_height_m: 9.9777824891234e-13
    impact_velocity_xy_mps: 2.457900809965663e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.3306690738754696e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.1055600879217309e-12
  worst_violation: 7.072201923483809e-05
  forward_simulation:
    pelvis_deviation_m: 0.00023502004965859295
    swing_foot_deviation_m: 0.002369139093691471
    forward_sim_deviation_m: 0.002369139093691471
    integrator_steps: 222
  forward_sim_deviation_m: 0.002369139093691471
  periodicity_residual: 1.2883150102283025e-10
  dynamics_residual_N: 3.6588044880877817
initial_guess: warm-primal-dual
problem_key: 9927bb5855ee924d
