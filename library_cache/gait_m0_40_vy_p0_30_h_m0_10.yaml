problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.3
  step_height_m: -0.1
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
iterations: 22
solve_time_s: 15.674627185995632
dynamics_time_s: 4.482917636014463
cost:
  total: 4422.936247771401
  torque: 4309.903254123907
  posture: 113.03299364749381
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.047232948553356e-07
    stance_foot_height_m: 1.0120998922974467e-07
    rod_closure_m: 6.87180312652913e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.859621969378428e-08
    average_torso_yaw_rad: 3.205440927663353e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0320074368831998e-12
    touchdown_foot_height_m: 3.2548963524448027e-13
    impact_velocity_xy_mps: 1.3016430598297712e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.729550084903167e-14
  worst_violation: 3.205440927663353e-07
  forward_simulation:
    pelvis_deviation_m: 1.1757563648856353e-07
    swing_foot_deviation_m: 1.2659730148342025e-06
    forward_sim_deviation_m: 1.2659730148342025e-06
    integrator_steps: 109
  forward_sim_deviation_m: 1.2659730148342025e-06
  periodicity_residual: 4.028638866948597e-09
  dynamics_residual_N: 0.04631127615277819
  pair:
    periodicity_a_to_b: 3.6916444345891364e-09
    periodicity_b_to_a: 4.028638866948597e-09
    average_sagittal_velocity_mps: -0.3999999999999985
    average_lateral_velocity_mps: 0.30000000000000043
    average_sagittal_velocity_error_mps: 1.4988010832439613e-15
    average_lateral_velocity_error_mps: 4.440892098500626e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_m0_30_h_m0_10
step_cost:
  total: 4316.864786757306
  torque: 4206.998559246002
  posture: 109.86622751130449
problem_key: c2435f6421ea5e79
