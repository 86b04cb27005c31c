problem:
  speed_mps: -0.2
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
iterations: 17
solve_time_s: 10.392782538001484
dynamics_time_s: 2.4428636049851775
cost:
  total: 3820.114088261883
  torque: 3748.0016562453948
  posture: 72.11243201648773
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.362469126026561e-08
    stance_foot_height_m: 3.924304249613986e-08
    rod_closure_m: 3.0012214935482007e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.651410120551896e-08
    average_torso_yaw_rad: 2.8209306788596657e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2720362938030614e-10
    touchdown_foot_height_m: 1.1594780691126516e-11
    impact_velocity_xy_mps: 1.0152666034268787e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.372680161348399e-14
  worst_violation: 2.8209306788596657e-07
  forward_simulation:
    pelvis_deviation_m: 9.957809091349481e-08
    swing_foot_deviation_m: 1.1540057398179215e-06
    forward_sim_deviation_m: 1.1540057398179215e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.1540057398179215e-06
  periodicity_residual: 4.153979660248552e-09
  dynamics_residual_N: 0.030913249292098044
  pair:
    periodicity_a_to_b: 4.153979660248552e-09
    periodicity_b_to_a: 3.968875839088781e-09
    average_sagittal_velocity_mps: -0.19999999999999998
    average_lateral_velocity_mps: -0.20000000000000023
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_p0_20
step_cost:
  total: 3804.020010658932
  torque: 3731.162352379942
  posture: 72.85765827898956
problem_key: b361f4cf618912c7
