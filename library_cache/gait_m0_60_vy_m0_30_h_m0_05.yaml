problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.3
  step_height_m: -0.05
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
solve_time_s: 5.327474170000642
dynamics_time_s: 1.2978681340027833
cost:
  total: 4118.677568215716
  torque: 3949.8259114435155
  posture: 168.85165677220033
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.8794982482861489e-07
    stance_foot_height_m: 1.8795069461202685e-07
    rod_closure_m: 1.0070455580546422e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1988545688570868e-07
    average_torso_yaw_rad: 3.622711199384107e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.313608519245603e-12
    touchdown_foot_height_m: 1.6588674878192933e-12
    impact_velocity_xy_mps: 1.4373495449415685e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5587531265737198e-13
  worst_violation: 3.622711199384107e-07
  forward_simulation:
    pelvis_deviation_m: 4.902995967187184e-08
    swing_foot_deviation_m: 1.5689937812237042e-05
    forward_sim_deviation_m: 1.5689937812237042e-05
    integrator_steps: 99
  forward_sim_deviation_m: 1.5689937812237042e-05
  periodicity_residual: 4.225371115496035e-09
  dynamics_residual_N: 0.31921365802754487
  pair:
    periodicity_a_to_b: 4.225371115496035e-09
    periodicity_b_to_a: 3.859313757459404e-09
    average_sagittal_velocity_mps: -0.5999999999999992
    average_lateral_velocity_mps: -0.3000000000000001
    average_sagittal_velocity_error_mps: 7.771561172376096e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_30_h_m0_05
step_cost:
  total: 4168.85815894063
  torque: 4001.604953921564
  posture: 167.2532050190663
problem_key: c48aced5206d5075
