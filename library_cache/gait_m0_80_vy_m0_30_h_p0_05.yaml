problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.3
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
iterations: 22
solve_time_s: 12.162553891001153
dynamics_time_s: 3.0641167409849004
cost:
  total: 4400.576284231753
  torque: 4230.111543675126
  posture: 170.4647405566261
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.272431575730093e-07
    stance_foot_height_m: 1.272430684359782e-07
    rod_closure_m: 9.922229704528718e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.104731987994418e-07
    average_torso_yaw_rad: 4.3820023198242776e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.9327263409323777e-13
    touchdown_foot_height_m: 8.677364382592145e-13
    impact_velocity_xy_mps: 7.375555027833158e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.212363542890671e-13
  worst_violation: 4.3820023198242776e-07
  forward_simulation:
    pelvis_deviation_m: 2.6141284096441963e-07
    swing_foot_deviation_m: 4.859502344619604e-06
    forward_sim_deviation_m: 4.859502344619604e-06
    integrator_steps: 104
  forward_sim_deviation_m: 4.859502344619604e-06
  periodicity_residual: 4.016889598723594e-09
  dynamics_residual_N: 0.12005769468975203
  pair:
    periodicity_a_to_b: 4.016889598723594e-09
    periodicity_b_to_a: 3.7004450614830375e-09
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: -0.3000000000000001
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_30_h_p0_05
step_cost:
  total: 4319.488263124635
  torque: 4155.543041974156
  posture: 163.94522115047826
problem_key: cfdbe954bfe60414
