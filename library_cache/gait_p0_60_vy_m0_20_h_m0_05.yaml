problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.2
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
iterations: 15
solve_time_s: 3.55453667799884
dynamics_time_s: 0.8570865810252144
cost:
  total: 4198.632329934103
  torque: 4048.0967394440313
  posture: 150.53559049007123
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3214057266452972e-07
    stance_foot_height_m: 8.512773221058811e-08
    rod_closure_m: 5.272526859556592e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1427483921262191e-07
    average_torso_yaw_rad: 3.581781367057975e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.1032422960010506e-12
    touchdown_foot_height_m: 2.328692794151266e-13
    impact_velocity_xy_mps: 1.0136749079014962e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.995204332975845e-15
  worst_violation: 3.581781367057975e-07
  forward_simulation:
    pelvis_deviation_m: 2.5485929947349035e-07
    swing_foot_deviation_m: 2.5240634426343975e-06
    forward_sim_deviation_m: 2.5240634426343975e-06
    integrator_steps: 108
  forward_sim_deviation_m: 2.5240634426343975e-06
  periodicity_residual: 4.447684220920678e-09
  dynamics_residual_N: 0.09786772732853422
  pair:
    periodicity_a_to_b: 4.447684220920678e-09
    periodicity_b_to_a: 4.421469412818624e-09
    average_sagittal_velocity_mps: 0.6000000000000001
    average_lateral_velocity_mps: -0.19999999999999984
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_20_h_m0_05
step_cost:
  total: 4254.960472277284
  torque: 4099.736305069689
  posture: 155.22416720759506
problem_key: 9edaee1c825c46e5
