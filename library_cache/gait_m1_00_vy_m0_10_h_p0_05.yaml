problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.1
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
iterations: 40
solve_time_s: 16.394368711000425
dynamics_time_s: 4.739847624034155
cost:
  total: 4488.943906390066
  torque: 4353.844836727763
  posture: 135.0990696623029
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1016333716927793e-06
    stance_foot_height_m: 1.9957367110995383e-06
    rod_closure_m: 2.7763413790182767e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2827179375426126e-05
    average_torso_yaw_rad: 2.5159583089649773e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.116312356633039e-13
    touchdown_foot_height_m: 6.372610772409359e-13
    impact_velocity_xy_mps: 1.9739765377835283e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2878587085651816e-14
  worst_violation: 1.2827179375426126e-05
  forward_simulation:
    pelvis_deviation_m: 2.102657961265082e-05
    swing_foot_deviation_m: 0.00025595892619680337
    forward_sim_deviation_m: 0.00025595892619680337
    integrator_steps: 104
  forward_sim_deviation_m: 0.00025595892619680337
  periodicity_residual: 8.882774250595915e-07
  dynamics_residual_N: 0.42252313312601153
  pair:
    periodicity_a_to_b: 3.61932569470369e-08
    periodicity_b_to_a: 8.882774250595915e-07
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: -0.09999999999999988
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.249000902703301e-16
initial_guess: warm-primal-dual from one step
partner: gait_m1_00_vy_p0_10_h_p0_05
step_cost:
  total: 4460.398646210281
  torque: 4327.362558378658
  posture: 133.0360878316235
problem_key: 5925bc251a492e17
