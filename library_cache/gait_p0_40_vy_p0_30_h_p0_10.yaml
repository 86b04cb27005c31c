problem:
  speed_mps: 0.4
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
iterations: 19
solve_time_s: 5.371730225000647
dynamics_time_s: 1.4166791200768785
cost:
  total: 4783.913692946489
  torque: 4667.042225951327
  posture: 116.8714669951618
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3402859794231503e-07
    stance_foot_height_m: 9.923690704599641e-08
    rod_closure_m: 1.4854362184735237e-10
    friction_cone_N: 4.8908866644180145e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.0722108572202324e-07
    average_torso_yaw_rad: 3.724296857802317e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.959959649348885e-12
    touchdown_foot_height_m: 6.124684093222754e-13
    impact_velocity_xy_mps: 3.342488352070516e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.3538059562279159e-12
  worst_violation: 3.724296857802317e-07
  forward_simulation:
    pelvis_deviation_m: 1.5529980956455403e-06
    swing_foot_deviation_m: 2.0946805829040908e-05
    forward_sim_deviation_m: 2.0946805829040908e-05
    integrator_steps: 104
  forward_sim_deviation_m: 2.0946805829040908e-05
  periodicity_residual: 4.023316790835452e-09
  dynamics_residual_N: 0.15246063324518389
  pair:
    periodicity_a_to_b: 4.023316790835452e-09
    periodicity_b_to_a: 3.6364757871609754e-09
    average_sagittal_velocity_mps: 0.40000000000000147
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 1.4432899320127035e-15
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_30_h_p0_10
step_cost:
  total: 4897.770739516386
  torque: 4779.667359151524
  posture: 118.10338036486215
problem_key: 3096e408fac1e689
