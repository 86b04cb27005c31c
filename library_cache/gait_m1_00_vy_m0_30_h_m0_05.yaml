problem:
  speed_mps: -1.0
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
iterations: 26
solve_time_s: 23.06206973100052
dynamics_time_s: 7.118200654898828
cost:
  total: 4356.458731409356
  torque: 4178.251088852796
  posture: 178.2076425565598
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.565342729396458e-06
    stance_foot_height_m: 1.798441457354083e-06
    rod_closure_m: 1.887758838137188e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0765246438706645e-05
    average_torso_yaw_rad: 2.3153247350176515e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.778902595158441e-13
    touchdown_foot_height_m: 9.159339953157541e-13
    impact_velocity_xy_mps: 2.375877272697835e-14
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.217248937900877e-15
  worst_violation: 1.0765246438706645e-05
  forward_simulation:
    pelvis_deviation_m: 1.4767714959870112e-05
    swing_foot_deviation_m: 0.00015607000768559913
    forward_sim_deviation_m: 0.00015607000768559913
    integrator_steps: 100
  forward_sim_deviation_m: 0.00015607000768559913
  periodicity_residual: 1.8027289832023285e-06
  dynamics_residual_N: 0.3965039258574272
  pair:
    periodicity_a_to_b: 2.483082117699098e-08
    periodicity_b_to_a: 1.8027289832023285e-06
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: -0.30000000000000016
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_30_h_m0_05
step_cost:
  total: 4399.60658667074
  torque: 4221.6023792284595
  posture: 178.00420744228052
problem_key: 50a962172da0cb2e
