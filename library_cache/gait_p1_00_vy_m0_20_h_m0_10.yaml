problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.2
  step_height_m: -0.1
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
solve_time_s: 8.357746484005474
dynamics_time_s: 2.4904021009788266
cost:
  total: 4812.327737950082
  torque: 4656.433625117041
  posture: 155.89411283304125
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.6769262995302023e-06
    stance_foot_height_m: 1.7932110942184276e-06
    rod_closure_m: 2.0016510671183596e-10
    friction_cone_N: 6.455010840092377e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0403045746693026e-05
    average_torso_yaw_rad: 5.156527227271907e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.72882552336053e-11
    touchdown_foot_height_m: 8.793465955392321e-12
    impact_velocity_xy_mps: 3.567599340947858e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.061018436615996e-14
  worst_violation: 1.0403045746693026e-05
  forward_simulation:
    pelvis_deviation_m: 8.121468014119122e-06
    swing_foot_deviation_m: 6.66356402288146e-05
    forward_sim_deviation_m: 6.66356402288146e-05
    integrator_steps: 103
  forward_sim_deviation_m: 6.66356402288146e-05
  periodicity_residual: 3.350159438753053e-08
  dynamics_residual_N: 0.5234899718941577
  pair:
    periodicity_a_to_b: 3.350159438753053e-08
    periodicity_b_to_a: 2.309384150578353e-08
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: -0.20000000000000007
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_20_h_m0_10
step_cost:
  total: 4873.343364490627
  torque: 4711.544733624815
  posture: 161.7986308658115
problem_key: 01bf7e6cb833ce52
