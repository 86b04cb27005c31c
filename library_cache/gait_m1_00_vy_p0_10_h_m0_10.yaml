problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.1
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
iterations: 20
solve_time_s: 21.212493931001518
dynamics_time_s: 5.878527149936417
cost:
  total: 4542.106966191948
  torque: 4393.124502339122
  posture: 148.98246385282698
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.1778363661638664e-06
    stance_foot_height_m: 2.7630269716499845e-06
    rod_closure_m: 1.581706987607845e-10
    friction_cone_N: 2.5865141550182742e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2039379864839656e-05
    average_torso_yaw_rad: 2.502365485386026e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1228670584851219e-11
    touchdown_foot_height_m: 1.2236323065906163e-12
    impact_velocity_xy_mps: 1.186863107793812e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1102230246251565e-15
  worst_violation: 1.2039379864839656e-05
  forward_simulation:
    pelvis_deviation_m: 1.5246763855629637e-05
    swing_foot_deviation_m: 0.00016969822610012948
    forward_sim_deviation_m: 0.00016969822610012948
    integrator_steps: 99
  forward_sim_deviation_m: 0.00016969822610012948
  periodicity_residual: 1.6672267066919488e-07
  dynamics_residual_N: 0.3248390772020784
  pair:
    periodicity_a_to_b: 1.6672267066919488e-07
    periodicity_b_to_a: 3.173728657657193e-08
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: 0.09999999999999999
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_m0_10_h_m0_10
step_cost:
  total: 4529.006860270616
  torque: 4379.885514389688
  posture: 149.1213458809279
problem_key: 573eaa008001a249
