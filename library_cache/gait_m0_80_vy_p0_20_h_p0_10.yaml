problem:
  speed_mps: -0.8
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
iterations: 45
solve_time_s: 26.007324547994358
dynamics_time_s: 7.1090127290081
cost:
  total: 4788.637752831388
  torque: 4640.557025450742
  posture: 148.08072738064638
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.3903375211895006e-06
    stance_foot_height_m: 2.3903375380857073e-06
    rod_closure_m: 4.5735093490151257e-10
    friction_cone_N: 3.056086727523552e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5179693881659531e-05
    average_torso_yaw_rad: 4.773616971772299e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.713430285632575e-11
    touchdown_foot_height_m: 5.3538423694377e-12
    impact_velocity_xy_mps: 1.4759200805958272e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.0190073491430667e-14
  worst_violation: 1.5179693881659531e-05
  forward_simulation:
    pelvis_deviation_m: 2.4676318512718556e-05
    swing_foot_deviation_m: 0.0003042788471379756
    forward_sim_deviation_m: 0.0003042788471379756
    integrator_steps: 102
  forward_sim_deviation_m: 0.0003042788471379756
  periodicity_residual: 2.0283303002743835e-06
  dynamics_residual_N: 0.41205636375072174
  pair:
    periodicity_a_to_b: 2.0283303002743835e-06
    periodicity_b_to_a: 2.5606901266073123e-08
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.20000000000000018
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m0_80_vy_m0_20_h_p0_10
step_cost:
  total: 4848.7256395924605
  torque: 4696.042590420957
  posture: 152.68304917150354
problem_key: 5c2638056eec8fc4
