problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.1
  step_height_m: -0.1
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
iterations: 15
solve_time_s: 3.7282158360030735
dynamics_time_s: 0.8892262839435716
cost:
  total: 4353.436923070426
  torque: 4274.292025114601
  posture: 79.1448979558257
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0782466923486833e-07
    stance_foot_height_m: 7.986360833073247e-08
    rod_closure_m: 6.619005343821982e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 5.4033199520317886e-08
    average_torso_yaw_rad: 2.1082772745848163e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.9328045831630297e-11
    touchdown_foot_height_m: 7.345291042071267e-12
    impact_velocity_xy_mps: 1.388035172911195e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.593925488436071e-14
  worst_violation: 2.1082772745848163e-07
  forward_simulation:
    pelvis_deviation_m: 1.345487953023493e-07
    swing_foot_deviation_m: 1.1296230472239123e-06
    forward_sim_deviation_m: 1.1296230472239123e-06
    integrator_steps: 110
  forward_sim_deviation_m: 1.1296230472239123e-06
  periodicity_residual: 4.336176417929494e-09
  dynamics_residual_N: 0.055065056801902657
  pair:
    periodicity_a_to_b: 4.336176417929494e-09
    periodicity_b_to_a: 4.281456467136735e-09
    average_sagittal_velocity_mps: 0.20000000000000037
    average_lateral_velocity_mps: -0.09999999999999984
    average_sagittal_velocity_error_mps: 3.608224830031759e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_p0_10_h_m0_10
step_cost:
  total: 4386.562783855682
  torque: 4306.722448907509
  posture: 79.84033494817315
problem_key: adc355015cd7fea0
