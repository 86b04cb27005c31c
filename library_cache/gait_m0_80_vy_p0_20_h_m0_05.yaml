problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.2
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
iterations: 12
solve_time_s: 10.252240320005512
dynamics_time_s: 2.9614748989770305
cost:
  total: 4164.891100562718
  torque: 4012.640590735483
  posture: 152.25050982723462
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.2800733749939184e-06
    stance_foot_height_m: 2.1286970239009495e-06
    rod_closure_m: 1.3596945791505277e-10
    friction_cone_N: 2.521451717060199e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1972456318696952e-05
    average_torso_yaw_rad: 4.865445077319348e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.308482520115844e-11
    touchdown_foot_height_m: 6.770681237888709e-12
    impact_velocity_xy_mps: 3.4665933318356323e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.8207657603852567e-14
  worst_violation: 1.1972456318696952e-05
  forward_simulation:
    pelvis_deviation_m: 1.2242728742461716e-05
    swing_foot_deviation_m: 0.0001636357758813562
    forward_sim_deviation_m: 0.0001636357758813562
    integrator_steps: 100
  forward_sim_deviation_m: 0.0001636357758813562
  periodicity_residual: 9.203120291401135e-07
  dynamics_residual_N: 0.37894914204097674
  pair:
    periodicity_a_to_b: 9.203120291401135e-07
    periodicity_b_to_a: 2.3618694749982794e-08
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.1999999999999999
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_20_h_m0_05
step_cost:
  total: 4138.676283528645
  torque: 3985.9373596438877
  posture: 152.7389238847573
problem_key: 0d70bb0aa93eb04e
