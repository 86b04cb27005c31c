problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.1
  step_height_m: 0.05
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
iterations: 13
solve_time_s: 3.2066599710015
dynamics_time_s: 0.752181145020586
cost:
  total: 4477.107144927999
  torque: 4341.705589835032
  posture: 135.40155509296707
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6618887140051886e-07
    stance_foot_height_m: 1.381242842463104e-07
    rod_closure_m: 1.0273915052039229e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.7183073994316285e-07
    average_torso_yaw_rad: 2.4001020340657167e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.9268081895425205e-11
    touchdown_foot_height_m: 3.614927801542933e-12
    impact_velocity_xy_mps: 1.155500695126932e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6697754290362354e-13
  worst_violation: 2.4001020340657167e-07
  forward_simulation:
    pelvis_deviation_m: 8.656973584563978e-08
    swing_foot_deviation_m: 3.2592202491151954e-06
    forward_sim_deviation_m: 3.2592202491151954e-06
    integrator_steps: 101
  forward_sim_deviation_m: 3.2592202491151954e-06
  periodicity_residual: 4.087677640818299e-09
  dynamics_residual_N: 0.09540868518097056
  pair:
    periodicity_a_to_b: 4.087677640818299e-09
    periodicity_b_to_a: 3.964523043187285e-09
    average_sagittal_velocity_mps: -0.9999999999999998
    average_lateral_velocity_mps: -0.1000000000000004
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_p0_10_h_p0_05
step_cost:
  total: 4447.395343259098
  torque: 4314.417561888131
  posture: 132.97778137096714
problem_key: 87d7056b73887356
