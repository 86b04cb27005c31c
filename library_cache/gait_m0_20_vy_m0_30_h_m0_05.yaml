problem:
  speed_mps: -0.2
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
iterations: 10
solve_time_s: 5.872935861996666
dynamics_time_s: 1.1799551109434105
cost:
  total: 4244.997342921664
  torque: 4136.126991598992
  posture: 108.87035132267197
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0159269325793474e-07
    stance_foot_height_m: 7.105011876756828e-08
    rod_closure_m: 4.205691350733787e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.417775120101812e-08
    average_torso_yaw_rad: 3.2098971788300373e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.2784815437657833e-11
    touchdown_foot_height_m: 6.4221267193076415e-12
    impact_velocity_xy_mps: 2.1496813010224436e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.156053113822054e-13
  worst_violation: 3.2098971788300373e-07
  forward_simulation:
    pelvis_deviation_m: 1.5242719095717462e-07
    swing_foot_deviation_m: 1.270819530228081e-06
    forward_sim_deviation_m: 1.270819530228081e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.270819530228081e-06
  periodicity_residual: 4.216377191834653e-09
  dynamics_residual_N: 0.03161455701524574
  pair:
    periodicity_a_to_b: 4.216377191834653e-09
    periodicity_b_to_a: 3.948007920584473e-09
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: -0.29999999999999993
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_p0_30_h_m0_05
step_cost:
  total: 4401.424118294425
  torque: 4289.503655633638
  posture: 111.9204626607871
problem_key: f5a431af03eedac5
