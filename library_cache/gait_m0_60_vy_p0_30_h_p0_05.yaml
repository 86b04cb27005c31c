problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.3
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
iterations: 29
solve_time_s: 36.98529415899975
dynamics_time_s: 10.800078437016055
cost:
  total: 4306.94518914633
  torque: 4144.751904854027
  posture: 162.1932842923033
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7496876799361072e-06
    stance_foot_height_m: 1.291226682277602e-06
    rod_closure_m: 3.201104936678689e-10
    friction_cone_N: 5.704050257382481e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1742315479015316e-05
    average_torso_yaw_rad: 3.849431198896681e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.521999226816697e-13
    touchdown_foot_height_m: 2.8299307341939084e-12
    impact_velocity_xy_mps: 1.6702128569079377e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.5425885275562905e-12
  worst_violation: 1.1742315479015316e-05
  forward_simulation:
    pelvis_deviation_m: 1.6019098095862837e-05
    swing_foot_deviation_m: 0.00020015769487612584
    forward_sim_deviation_m: 0.00020015769487612584
    integrator_steps: 100
  forward_sim_deviation_m: 0.00020015769487612584
  periodicity_residual: 1.263771072235187e-07
  dynamics_residual_N: 0.3090770516500818
  pair:
    periodicity_a_to_b: 1.263771072235187e-07
    periodicity_b_to_a: 2.49761127335546e-08
    average_sagittal_velocity_mps: -0.6000000000000014
    average_lateral_velocity_mps: 0.29999999999999916
    average_sagittal_velocity_error_mps: 1.4432899320127035e-15
    average_lateral_velocity_error_mps: 8.326672684688674e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_30_h_p0_05
step_cost:
  total: 4383.343840862923
  torque: 4215.251602848574
  posture: 168.0922380143485
problem_key: 9839eee36eb49e11
