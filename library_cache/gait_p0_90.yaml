problem:
  speed_mps: 0.9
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
iterations: 19
solve_time_s: 3.822412856000028
dynamics_time_s: 0.8030417919981119
cost:
  total: 3892.340019294542
  torque: 3764.187052065523
  posture: 128.15296722901917
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7446359460118743e-05
    stance_foot_height_m: 1.0291514661316115e-05
    rod_closure_m: 3.749986987600096e-10
    friction_cone_N: 4.7263066704772427e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 5.7784378909353507e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.079101424285909e-05
    average_torso_yaw_rad: 6.613754947285173e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.2543642381282104e-14
    touchdown_foot_height_m: 4.572314749040629e-13
    impact_velocity_xy_mps: 2.296223974851408e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.020605904817785e-13
  worst_violation: 6.079101424285909e-05
  forward_simulation:
    pelvis_deviation_m: 5.165598616451327e-05
    swing_foot_deviation_m: 0.0015780058162883019
    forward_sim_deviation_m: 0.0015780058162883019
    integrator_steps: 197
  forward_sim_deviation_m: 0.0015780058162883019
  periodicity_residual: 1.9733104039687532e-11
  dynamics_residual_N: 2.468436982734042
initial_guess: warm-primal-dual
problem_key: 99d5519309b7e3dd
