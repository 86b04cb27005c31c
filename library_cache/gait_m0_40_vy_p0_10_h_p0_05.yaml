problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.1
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
iterations: 17
solve_time_s: 8.433157551000477
dynamics_time_s: 1.8375189459766261
cost:
  total: 4140.133334867158
  torque: 4026.8991085874068
  posture: 113.23422627975074
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.626796255128966e-08
    stance_foot_height_m: 8.517964392856792e-08
    rod_closure_m: 6.783518191610938e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.922149488032337e-08
    average_torso_yaw_rad: 3.23300544586197e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.702796798427441e-12
    touchdown_foot_height_m: 8.51624326614342e-13
    impact_velocity_xy_mps: 2.763189677068567e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.6118664442929e-13
  worst_violation: 3.23300544586197e-07
  forward_simulation:
    pelvis_deviation_m: 5.275376969354889e-08
    swing_foot_deviation_m: 2.3544314878687825e-06
    forward_sim_deviation_m: 2.3544314878687825e-06
    integrator_steps: 112
  forward_sim_deviation_m: 2.3544314878687825e-06
  periodicity_residual: 4.015907939525221e-09
  dynamics_residual_N: 0.06961221304591447
  pair:
    periodicity_a_to_b: 3.947028259787544e-09
    periodicity_b_to_a: 4.015907939525221e-09
    average_sagittal_velocity_mps: -0.3999999999999986
    average_lateral_velocity_mps: 0.10000000000000189
    average_sagittal_velocity_error_mps: 1.4432899320127035e-15
    average_lateral_velocity_error_mps: 1.887379141862766e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_m0_10_h_p0_05
step_cost:
  total: 4175.124881533667
  torque: 4058.5122270578677
  posture: 116.61265447579919
problem_key: 99367836a8fa0b72
