problem:
  speed_mps: -0.8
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
solve_time_s: 8.436922934000904
dynamics_time_s: 2.020425596012501
cost:
  total: 4208.51184246673
  torque: 4033.026294568378
  posture: 175.48554789835157
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7341104650153705e-07
    stance_foot_height_m: 1.734110283355128e-07
    rod_closure_m: 6.467071322902029e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1457623383609378e-07
    average_torso_yaw_rad: 4.5124125619129367e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.541389703940529e-13
    touchdown_foot_height_m: 8.683401220288545e-13
    impact_velocity_xy_mps: 6.797715168538332e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.440892098500626e-14
  worst_violation: 4.5124125619129367e-07
  forward_simulation:
    pelvis_deviation_m: 1.957502336812565e-07
    swing_foot_deviation_m: 2.7717721696493723e-06
    forward_sim_deviation_m: 2.7717721696493723e-06
    integrator_steps: 97
  forward_sim_deviation_m: 2.7717721696493723e-06
  periodicity_residual: 4.114101032071105e-09
  dynamics_residual_N: 0.1144008326457513
  pair:
    periodicity_a_to_b: 4.114101032071105e-09
    periodicity_b_to_a: 3.7054359025567862e-09
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: -0.29999999999999993
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_p0_30_h_m0_05
step_cost:
  total: 4251.733850010145
  torque: 4077.347601039503
  posture: 174.386248970642
problem_key: 88eea887da95412e
