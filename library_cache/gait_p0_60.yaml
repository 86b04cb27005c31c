problem:
  speed_mps: 0.6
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
iterations: 33
solve_time_s: 10.566915869999775
dynamics_time_s: 6.260578181004803
cost:
  total: 3604.6162868903593
  torque: 3485.1357606692873
  posture: 119.48052622107186
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2952071331132076e-05
    stance_foot_height_m: 6.387132701062004e-06
    rod_closure_m: 3.2390035098472936e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 1.3468637273611472e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.066718922505482e-05
    average_torso_yaw_rad: 5.285758472150376e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.168348589011139e-12
    touchdown_foot_height_m: 6.813438702124586e-13
    impact_velocity_xy_mps: 1.562704826651995e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.6653345369377348e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 8.630873793435967e-13
  worst_violation: 8.066718922505482e-05
  forward_simulation:
    pelvis_deviation_m: 0.00011342678983693869
    swing_foot_deviation_m: 0.002481420081777038
    forward_sim_deviation_m: 0.002481420081777038
    integrator_steps: 173
  forward_sim_deviation_m: 0.002481420081777038
  periodicity_residual: 2.409067390019004e-11
  dynamics_residual_N: 2.2551592734826773
initial_guess: warm-primal-dual
problem_key: 51b89bca24e1282d
