problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.2
  step_height_m: 0.0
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
solve_time_s: 6.135677632999432
dynamics_time_s: 1.3947036060417304
cost:
  total: 3820.2597245651505
  torque: 3728.756269445927
  posture: 91.5034551192233
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.315740777058544e-08
    stance_foot_height_m: 5.178245259668257e-08
    rod_closure_m: 3.163813655504555e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.615677078626253e-08
    average_torso_yaw_rad: 2.842102063313175e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.876990158992592e-13
    touchdown_foot_height_m: 4.315853230352218e-13
    impact_velocity_xy_mps: 7.961680360130119e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.150635556423367e-14
  worst_violation: 2.842102063313175e-07
  forward_simulation:
    pelvis_deviation_m: 1.0895415342494036e-07
    swing_foot_deviation_m: 1.696814782444961e-06
    forward_sim_deviation_m: 1.696814782444961e-06
    integrator_steps: 109
  forward_sim_deviation_m: 1.696814782444961e-06
  periodicity_residual: 4.269185893690519e-09
  dynamics_residual_N: 0.05186434652385419
  pair:
    periodicity_a_to_b: 4.269185893690519e-09
    periodicity_b_to_a: 4.1934153927059015e-09
    average_sagittal_velocity_mps: 0.4000000000000001
    average_lateral_velocity_mps: -0.19999999999999996
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_20
step_cost:
  total: 3805.976189035442
  torque: 3712.939461622827
  posture: 93.03672741261508
problem_key: 274c6e752b03820b
