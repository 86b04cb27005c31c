problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.3
  step_height_m: 0.05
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
solve_time_s: 10.416876264003804
dynamics_time_s: 3.1931096200132743
cost:
  total: 4308.4870965206455
  torque: 4201.548479778134
  posture: 106.93861674251204
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.4164515283336963e-06
    stance_foot_height_m: 8.727845442410564e-07
    rod_closure_m: 2.519594533012537e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1514632542404276e-05
    average_torso_yaw_rad: 2.6009693677463467e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.944289897943107e-12
    touchdown_foot_height_m: 9.748521434538304e-13
    impact_velocity_xy_mps: 8.295608644459662e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.4688250615790821e-12
  worst_violation: 1.1514632542404276e-05
  forward_simulation:
    pelvis_deviation_m: 1.5351465741285185e-05
    swing_foot_deviation_m: 0.00015907301255840023
    forward_sim_deviation_m: 0.00015907301255840023
    integrator_steps: 100
  forward_sim_deviation_m: 0.00015907301255840023
  periodicity_residual: 3.867286457737151e-08
  dynamics_residual_N: 0.1909478085083549
  pair:
    periodicity_a_to_b: 2.3933543147336422e-08
    periodicity_b_to_a: 3.867286457737151e-08
    average_sagittal_velocity_mps: -0.4000000000000052
    average_lateral_velocity_mps: 0.29999999999999793
    average_sagittal_velocity_error_mps: 5.162537064506978e-15
    average_lateral_velocity_error_mps: 2.0539125955565396e-15
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_30_h_p0_05
step_cost:
  total: 4432.37451531331
  torque: 4322.813455669707
  posture: 109.56105964360371
problem_key: 22c8b01fdbaca24b
