problem:
  speed_mps: 0.5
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
iterations: 20
solve_time_s: 5.139504079001199
dynamics_time_s: 1.1779550980209024
cost:
  total: 3832.4106728748598
  torque: 3695.3291574779496
  posture: 137.0815153969099
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.074068976766547e-08
    stance_foot_height_m: 5.652577310388818e-08
    rod_closure_m: 3.371769530247093e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1878409493418802e-07
    average_torso_yaw_rad: 3.144849023838277e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.2804040144280467e-13
    touchdown_foot_height_m: 6.322581347362188e-13
    impact_velocity_xy_mps: 8.633537895014198e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.8989254613188677e-12
  worst_violation: 3.144849023838277e-07
  forward_simulation:
    pelvis_deviation_m: 2.182512796761776e-07
    swing_foot_deviation_m: 3.025653098744164e-06
    forward_sim_deviation_m: 3.025653098744164e-06
    integrator_steps: 109
  forward_sim_deviation_m: 3.025653098744164e-06
  periodicity_residual: 4.313142287770688e-09
  dynamics_residual_N: 0.06832539642653757
  pair:
    periodicity_a_to_b: 4.313142287770688e-09
    periodicity_b_to_a: 4.256815122616331e-09
    average_sagittal_velocity_mps: 0.49999999999999967
    average_lateral_velocity_mps: -0.2000000000000001
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_p0_20
step_cost:
  total: 3825.3449840705
  torque: 3684.296176582932
  posture: 141.0488074875681
problem_key: 5f3b9f1c39471e53
