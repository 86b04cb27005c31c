problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.2
  step_height_m: -0.1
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
iterations: 10
solve_time_s: 7.8547896960008075
dynamics_time_s: 2.106590429022617
cost:
  total: 4400.512618976428
  torque: 4315.879451340784
  posture: 84.6331676356442
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5603124409596658e-06
    stance_foot_height_m: 1.3757220460181019e-06
    rod_closure_m: 1.0954670504048636e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.834214836284575e-06
    average_torso_yaw_rad: 2.9409914758152353e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.346559289123682e-11
    touchdown_foot_height_m: 5.626721311102756e-12
    impact_velocity_xy_mps: 7.0947531703724476e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.55351295663786e-14
  worst_violation: 7.834214836284575e-06
  forward_simulation:
    pelvis_deviation_m: 8.288085331500805e-06
    swing_foot_deviation_m: 8.44776888431475e-05
    forward_sim_deviation_m: 8.44776888431475e-05
    integrator_steps: 99
  forward_sim_deviation_m: 8.44776888431475e-05
  periodicity_residual: 1.6983202622000704e-08
  dynamics_residual_N: 0.1616250604297953
  pair:
    periodicity_a_to_b: 1.5214143028741134e-08
    periodicity_b_to_a: 1.6983202622000704e-08
    average_sagittal_velocity_mps: -0.19999999999999998
    average_lateral_velocity_mps: 0.20000000000000007
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_20_h_m0_10
step_cost:
  total: 4317.963150238183
  torque: 4235.9513936785515
  posture: 82.0117565596314
problem_key: 2ac56abb62ec429e
