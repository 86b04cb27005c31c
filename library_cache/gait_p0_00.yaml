problem:
  speed_mps: 0.0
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
iterations: 87
solve_time_s: 31.266866517999915
dynamics_time_s: 17.37922370200249
cost:
  total: 3520.445781919005
  torque: 3458.3248057798555
  posture: 62.120976139149796
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.4601102518917495e-06
    stance_foot_height_m: 2.4739581313201753e-06
    rod_closure_m: 2.1695456542403235e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.47010481320759e-05
    average_torso_yaw_rad: 4.279060884819895e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0371555387464493e-11
    touchdown_foot_height_m: 2.029709733619711e-12
    impact_velocity_xy_mps: 1.8489487718653663e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.8388068845354155e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 8.518519223343901e-12
  worst_violation: 8.47010481320759e-05
  forward_simulation:
    pelvis_deviation_m: 0.00023922570364726798
    swing_foot_deviation_m: 0.00285291967679856
    forward_sim_deviation_m: 0.00285291967679856
    integrator_steps: 173
  forward_sim_deviation_m: 0.00285291967679856
  periodicity_residual: 6.576722499929133e-10
  dynamics_residual_N: 1.2208943568768866
initial_guess: cold
problem_key: 9a53fdd12a0537df
