problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.2
  step_height_m: 0.1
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
iterations: 9
solve_time_s: 2.6169258849986363
dynamics_time_s: 0.6944275350615499
cost:
  total: 4717.622816511582
  torque: 4632.238058372395
  posture: 85.38475813918633
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.611154599332921e-06
    stance_foot_height_m: 1.288903385777973e-06
    rod_closure_m: 2.9303037774042195e-10
    friction_cone_N: 9.464603219965352e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4139628580725686e-05
    average_torso_yaw_rad: 3.687239197010337e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.553196388437687e-11
    touchdown_foot_height_m: 6.63225030450576e-12
    impact_velocity_xy_mps: 2.1288804052943533e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.973799150320701e-14
  worst_violation: 1.4139628580725686e-05
  forward_simulation:
    pelvis_deviation_m: 1.9107301508061836e-05
    swing_foot_deviation_m: 0.00016304338677851528
    forward_sim_deviation_m: 0.00016304338677851528
    integrator_steps: 102
  forward_sim_deviation_m: 0.00016304338677851528
  periodicity_residual: 1.7596315959877984e-08
  dynamics_residual_N: 0.22140569833411838
  pair:
    periodicity_a_to_b: 1.6563618698839377e-08
    periodicity_b_to_a: 1.7596315959877984e-08
    average_sagittal_velocity_mps: 1.0408340855860843e-16
    average_lateral_velocity_mps: 0.20000000000000012
    average_sagittal_velocity_error_mps: 1.0408340855860843e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_20_h_p0_10
step_cost:
  total: 4814.157028128353
  torque: 4728.070151131568
  posture: 86.08687699678502
problem_key: a0f58ff328626ea5
