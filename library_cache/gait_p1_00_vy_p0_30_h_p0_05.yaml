problem:
  speed_mps: 1.0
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
solve_time_s: 13.288504336996994
dynamics_time_s: 3.9511468389828224
cost:
  total: 4711.1119643778675
  torque: 4527.118950139222
  posture: 183.99301423864677
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.282533560064471e-06
    stance_foot_height_m: 1.746107355753146e-06
    rod_closure_m: 2.543022459278177e-10
    friction_cone_N: 8.81781977960502e-06
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0898455663027671e-05
    average_torso_yaw_rad: 6.280938588849871e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.776258523675975e-10
    touchdown_foot_height_m: 5.138224568046468e-11
    impact_velocity_xy_mps: 5.4835252115935373e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.231193504570911e-13
  worst_violation: 1.0898455663027671e-05
  forward_simulation:
    pelvis_deviation_m: 1.102921351212652e-05
    swing_foot_deviation_m: 3.3893961119173664e-05
    forward_sim_deviation_m: 3.3893961119173664e-05
    integrator_steps: 103
  forward_sim_deviation_m: 3.3893961119173664e-05
  periodicity_residual: 1.8589054162632124e-06
  dynamics_residual_N: 0.6143155116595622
  pair:
    periodicity_a_to_b: 1.8589054162632124e-06
    periodicity_b_to_a: 1.2833148632651614e-06
    average_sagittal_velocity_mps: 1.0000000000000004
    average_lateral_velocity_mps: 0.2999999999999986
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 1.3877787807814457e-15
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_30_h_p0_05
step_cost:
  total: 4748.190020522993
  torque: 4568.905128769123
  posture: 179.28489175387082
problem_key: dc88f4b3d82e2ed8
