problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.2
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
iterations: 13
solve_time_s: 7.889893403000315
dynamics_time_s: 2.5506671230250504
cost:
  total: 5091.579198371055
  torque: 4923.638241208417
  posture: 167.94095716263806
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4557813970427222e-06
    stance_foot_height_m: 2.4091187678862425e-06
    rod_closure_m: 3.2390634618906233e-10
    friction_cone_N: 4.0806633159846335e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.247089387989641e-05
    average_torso_yaw_rad: 6.510897270287086e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.945004249304267e-12
    touchdown_foot_height_m: 1.278560590733946e-12
    impact_velocity_xy_mps: 7.618167381651109e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.078337502098293e-13
  worst_violation: 1.247089387989641e-05
  forward_simulation:
    pelvis_deviation_m: 1.3920647313843365e-05
    swing_foot_deviation_m: 8.955196362418463e-05
    forward_sim_deviation_m: 8.955196362418463e-05
    integrator_steps: 103
  forward_sim_deviation_m: 8.955196362418463e-05
  periodicity_residual: 2.300415546940826e-08
  dynamics_residual_N: 0.6905568161859108
  pair:
    periodicity_a_to_b: 2.300415546940826e-08
    periodicity_b_to_a: 1.911968938728137e-08
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: -0.19999999999999934
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 6.661338147750939e-16
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_20_h_p0_10
step_cost:
  total: 5069.9848066416
  torque: 4897.901824458089
  posture: 172.08298218351035
problem_key: d75d4d7be61f248f
