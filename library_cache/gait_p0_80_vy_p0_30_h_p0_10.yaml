problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.3
  step_height_m: 0.1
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
iterations: 18
solve_time_s: 5.082301540998742
dynamics_time_s: 1.2922500469358056
cost:
  total: 4950.0505790631505
  torque: 4764.867752641946
  posture: 185.18282642120377
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6524889241698038e-07
    stance_foot_height_m: 1.348724920149924e-07
    rod_closure_m: 2.515344599274272e-10
    friction_cone_N: 1.349474296995182e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.2246217711212787e-07
    average_torso_yaw_rad: 5.099122663476327e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.184447568065227e-13
    touchdown_foot_height_m: 1.2237433288930788e-13
    impact_velocity_xy_mps: 2.3554711783488336e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2212453270876722e-14
  worst_violation: 5.099122663476327e-07
  forward_simulation:
    pelvis_deviation_m: 1.378783187473244e-06
    swing_foot_deviation_m: 1.520359510018896e-05
    forward_sim_deviation_m: 1.520359510018896e-05
    integrator_steps: 103
  forward_sim_deviation_m: 1.520359510018896e-05
  periodicity_residual: 3.7788567830432385e-09
  dynamics_residual_N: 0.2173913969865282
  pair:
    periodicity_a_to_b: 3.7788567830432385e-09
    periodicity_b_to_a: 3.3220688422375133e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_30_h_p0_10
step_cost:
  total: 4994.750426432754
  torque: 4812.909506857016
  posture: 181.84091957573725
problem_key: ceaf31fdb63a45e4
