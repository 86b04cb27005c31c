problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.2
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
iterations: 14
solve_time_s: 3.753880622003635
dynamics_time_s: 0.8490489909963799
cost:
  total: 4505.257201062073
  torque: 4356.344727621459
  posture: 148.9124734406144
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4307357018572553e-07
    stance_foot_height_m: 1.3022174921717422e-07
    rod_closure_m: 1.3020429179277926e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.0312094850178174e-07
    average_torso_yaw_rad: 2.100953025788166e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.2978782085705594e-11
    touchdown_foot_height_m: 4.715304535718445e-12
    impact_velocity_xy_mps: 1.1657112775065315e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.267519919196275e-13
  worst_violation: 2.100953025788166e-07
  forward_simulation:
    pelvis_deviation_m: 1.5325005914916835e-07
    swing_foot_deviation_m: 4.40854945760905e-06
    forward_sim_deviation_m: 4.40854945760905e-06
    integrator_steps: 102
  forward_sim_deviation_m: 4.40854945760905e-06
  periodicity_residual: 4.195777281168489e-09
  dynamics_residual_N: 0.08750351250063648
  pair:
    periodicity_a_to_b: 4.195777281168489e-09
    periodicity_b_to_a: 3.946534321563888e-09
    average_sagittal_velocity_mps: -1.0000000000000002
    average_lateral_velocity_mps: -0.20000000000000018
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_20_h_p0_05
step_cost:
  total: 4446.7640575055275
  torque: 4302.683531120287
  posture: 144.08052638524111
problem_key: 71f91101a48bcdbe
