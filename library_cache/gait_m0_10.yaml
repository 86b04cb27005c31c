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
solve_time_s: 2.6444350749998193
dynamics_time_s: 0.5136423740000282
cost:
  total: 3519.4851840565634
  torque: 3454.6707439910365
  posture: 64.81444006552707
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.1339953334054185e-06
    stance_foot_height_m: 2.62608446201934e-06
    rod_closure_m: 2.161389955901427e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.191449305960178e-05
    average_torso_yaw_rad: 4.0331117056800726e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.6109445124608088e-10
    touchdown_foot_height_m: 1.492945350678454e-11
    impact_velocity_xy_mps: 8.110843940922763e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.7755575615628914e-17
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.9332981316420046e-12
  worst_violation: 7.191449305960178e-05
  forward_simulation:
    pelvis_deviation_m: 0.000206580567896513
    swing_foot_deviation_m: 0.002307226664789967
    forward_sim_deviation_m: 0.002307226664789967
    integrator_steps: 211
  forward_sim_deviation_m: 0.002307226664789967
  periodicity_residual: 1.9810941775944002e-10
  dynamics_residual_N: 1.6881204900160327
initial_guess: warm-primal-dual
problem_key: 04adc7e5d990b231
