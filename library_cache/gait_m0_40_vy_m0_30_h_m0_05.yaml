problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.3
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
iterations: 15
solve_time_s: 11.461723023996456
dynamics_time_s: 3.52675919894682
cost:
  total: 4149.003123198207
  torque: 4042.5419455357114
  posture: 106.46117766249522
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.355759980879335e-06
    stance_foot_height_m: 1.121392358346962e-06
    rod_closure_m: 1.0422984697555648e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.231480495571865e-06
    average_torso_yaw_rad: 2.7935004977622246e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.433140760730395e-11
    touchdown_foot_height_m: 8.967139530913215e-12
    impact_velocity_xy_mps: 2.7449389983225103e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0464962230116726e-12
  worst_violation: 8.231480495571865e-06
  forward_simulation:
    pelvis_deviation_m: 1.1924082219983793e-05
    swing_foot_deviation_m: 0.00011609646183863948
    forward_sim_deviation_m: 0.00011609646183863948
    integrator_steps: 101
  forward_sim_deviation_m: 0.00011609646183863948
  periodicity_residual: 3.922734709282949e-08
  dynamics_residual_N: 0.22051729018785693
  pair:
    periodicity_a_to_b: 3.922734709282949e-08
    periodicity_b_to_a: 2.2028405377572113e-08
    average_sagittal_velocity_mps: -0.40000000000000013
    average_lateral_velocity_mps: -0.30000000000000027
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_30_h_m0_05
step_cost:
  total: 4259.152357283477
  torque: 4149.909745706331
  posture: 109.24261157714565
problem_key: 2c75697d6aa06e1b
