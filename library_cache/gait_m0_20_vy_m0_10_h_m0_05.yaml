problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.1
  step_height_m: -0.05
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
iterations: 10
solve_time_s: 8.294554081003298
dynamics_time_s: 2.1742193719837815
cost:
  total: 4019.2128108580823
  torque: 3945.1906844905284
  posture: 74.02212636755414
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1289812423830323e-06
    stance_foot_height_m: 6.69767862310211e-07
    rod_closure_m: 1.133335647551803e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.209183895311374e-06
    average_torso_yaw_rad: 2.665717666584474e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.930823761181069e-12
    touchdown_foot_height_m: 1.0758754998008158e-12
    impact_velocity_xy_mps: 2.2398749521812533e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.9745984281580604e-14
  worst_violation: 9.209183895311374e-06
  forward_simulation:
    pelvis_deviation_m: 1.0195422236861684e-05
    swing_foot_deviation_m: 9.193555198569728e-05
    forward_sim_deviation_m: 9.193555198569728e-05
    integrator_steps: 100
  forward_sim_deviation_m: 9.193555198569728e-05
  periodicity_residual: 1.7333020144172373e-08
  dynamics_residual_N: 0.15328499353710612
  pair:
    periodicity_a_to_b: 1.7333020144172373e-08
    periodicity_b_to_a: 1.67716744173263e-08
    average_sagittal_velocity_mps: -0.20000000000000004
    average_lateral_velocity_mps: -0.10000000000000005
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_p0_10_h_m0_05
step_cost:
  total: 4052.7372210280096
  torque: 3977.6088311540966
  posture: 75.12838987391316
problem_key: f31e641c7c8f12f6
