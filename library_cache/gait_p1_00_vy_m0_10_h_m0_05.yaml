problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.1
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
iterations: 14
solve_time_s: 3.437004979001358
dynamics_time_s: 0.7590560069947969
cost:
  total: 4469.1176890928145
  torque: 4325.671353168672
  posture: 143.44633592414334
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5753527278505874e-07
    stance_foot_height_m: 1.3567674736481017e-07
    rod_closure_m: 6.686440290337714e-11
    friction_cone_N: 1.8319052453425363e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 1.7663851623050952e-07
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5185003604057057e-07
    average_torso_yaw_rad: 4.80076233645016e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.817055838488088e-12
    touchdown_foot_height_m: 4.873115799775007e-13
    impact_velocity_xy_mps: 2.2531143617499083e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7852386235972517e-13
  worst_violation: 4.80076233645016e-07
  forward_simulation:
    pelvis_deviation_m: 4.1472279212202856e-07
    swing_foot_deviation_m: 2.106820907283528e-06
    forward_sim_deviation_m: 2.106820907283528e-06
    integrator_steps: 101
  forward_sim_deviation_m: 2.106820907283528e-06
  periodicity_residual: 4.519002949621154e-09
  dynamics_residual_N: 0.13743400033300723
  pair:
    periodicity_a_to_b: 4.501576444937427e-09
    periodicity_b_to_a: 4.519002949621154e-09
    average_sagittal_velocity_mps: 0.9999999999999998
    average_lateral_velocity_mps: -0.10000000000000048
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 4.718447854656915e-16
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_p0_10_h_m0_05
step_cost:
  total: 4499.363512392236
  torque: 4353.503844531925
  posture: 145.85966786031088
problem_key: e2b026f0fe203c3b
