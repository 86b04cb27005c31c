problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.2
  step_height_m: 0.1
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
solve_time_s: 6.645091985999898
dynamics_time_s: 1.6531680980115198
cost:
  total: 4924.765495077208
  torque: 4775.6796433127465
  posture: 149.085851764461
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4364434425262473e-07
    stance_foot_height_m: 1.4363959536384252e-07
    rod_closure_m: 2.0481583096199074e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.9955547436281864e-07
    average_torso_yaw_rad: 1.8924854970018418e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.694909761667778e-11
    touchdown_foot_height_m: 4.25570689799315e-12
    impact_velocity_xy_mps: 9.618059820803992e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.6629367034256575e-15
  worst_violation: 1.9955547436281864e-07
  forward_simulation:
    pelvis_deviation_m: 3.365628610968529e-07
    swing_foot_deviation_m: 7.486163577445427e-06
    forward_sim_deviation_m: 7.486163577445427e-06
    integrator_steps: 103
  forward_sim_deviation_m: 7.486163577445427e-06
  periodicity_residual: 4.046417423353432e-09
  dynamics_residual_N: 0.20911877726754646
  pair:
    periodicity_a_to_b: 4.046417423353432e-09
    periodicity_b_to_a: 3.854542907077985e-09
    average_sagittal_velocity_mps: -1.0000000000000002
    average_lateral_velocity_mps: -0.19999999999999998
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_20_h_p0_10
step_cost:
  total: 4861.104037923483
  torque: 4717.728980486655
  posture: 143.37505743682775
problem_key: b2d8f8c1abac2c7f
