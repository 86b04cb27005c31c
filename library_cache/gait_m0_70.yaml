problem:
  speed_mps: -0.7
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
iterations: 37
solve_time_s: 5.053666353999688
dynamics_time_s: 1.0248462380018282
cost:
  total: 3685.3648162996
  torque: 3569.733221842578
  posture: 115.63159445702179
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.100059208099859e-05
    stance_foot_height_m: 8.687961450128123e-06
    rod_closure_m: 5.480613740616036e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.3551025395807113e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.213778547868264e-05
    average_torso_yaw_rad: 1.101339682958724e-06
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.142494030209751e-13
    touchdown_foot_height_m: 9.573460080236629e-12
    impact_velocity_xy_mps: 3.8377517830312513e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.6814328535351706e-11
  worst_violation: 7.213778547868264e-05
  forward_simulation:
    pelvis_deviation_m: 0.00018654309018579954
    swing_foot_deviation_m: 0.002235773724664497
    forward_sim_deviation_m: 0.002235773724664497
    integrator_steps: 211
  forward_sim_deviation_m: 0.002235773724664497
  periodicity_residual: 9.036396075856601e-10
  dynamics_residual_N: 4.518586475190702
initial_guess: warm-primal-dual
problem_key: 469c5c1daba0a556
