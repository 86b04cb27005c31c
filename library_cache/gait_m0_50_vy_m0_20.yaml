problem:
  speed_mps: -0.5
  lateral_speed_mps: -0.2
  step_height_m: 0.0
  step_time_s: 0.4
  num_knots: 11
  refined_end_intervals: 2
  collocation: lobatto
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
    cold_start: auto
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    banded_stage_mu_init: 1.0e-07
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 20
solve_time_s: 4.423932142002741
dynamics_time_s: 1.0102392719199997
cost:
  total: 3755.9396160739643
  torque: 3618.5251722212274
  posture: 137.41444385273653
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2766016124765578e-07
    stance_foot_height_m: 1.006795060723431e-07
    rod_closure_m: 6.177969247289639e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.6603185323538928e-07
    average_torso_yaw_rad: 3.336778227954352e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.7440722335079576e-12
    touchdown_foot_height_m: 1.2046197372939105e-12
    impact_velocity_xy_mps: 9.584971705223211e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.312239371666692e-12
  worst_violation: 3.336778227954352e-07
  forward_simulation:
    pelvis_deviation_m: 1.4192017914696983e-07
    swing_foot_deviation_m: 5.341768397230112e-06
    forward_sim_deviation_m: 5.341768397230112e-06
    integrator_steps: 102
  forward_sim_deviation_m: 5.341768397230112e-06
  periodicity_residual: 4.303610912081979e-09
  dynamics_residual_N: 0.17806754712872497
  pair:
    periodicity_a_to_b: 4.303610912081979e-09
    periodicity_b_to_a: 4.065500158745294e-09
    average_sagittal_velocity_mps: -0.5000000000000002
    average_lateral_velocity_mps: -0.19999999999999954
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 4.718447854656915e-16
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_p0_20
step_cost:
  total: 3725.63061054846
  torque: 3591.6945313474293
  posture: 133.93607920103045
problem_key: 279c2d4ba1c1db26
