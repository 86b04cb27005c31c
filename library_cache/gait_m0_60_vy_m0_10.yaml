problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.1
  step_height_m: 0.0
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
iterations: 14
solve_time_s: 5.595036311002332
dynamics_time_s: 1.4852727339748526
cost:
  total: 3768.207385484475
  torque: 3635.621578776705
  posture: 132.5858067077698
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.8621737670476701e-06
    stance_foot_height_m: 5.817479640027323e-07
    rod_closure_m: 1.4576351237138852e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.73249954270012e-06
    average_torso_yaw_rad: 4.877520644276309e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.4093850518365005e-12
    touchdown_foot_height_m: 1.0244652348667671e-12
    impact_velocity_xy_mps: 1.8942208912520186e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.784883848671598e-13
  worst_violation: 9.73249954270012e-06
  forward_simulation:
    pelvis_deviation_m: 9.949660796770007e-06
    swing_foot_deviation_m: 0.00012105621927948159
    forward_sim_deviation_m: 0.00012105621927948159
    integrator_steps: 101
  forward_sim_deviation_m: 0.00012105621927948159
  periodicity_residual: 4.466275388415042e-08
  dynamics_residual_N: 0.34667111648121285
  pair:
    periodicity_a_to_b: 2.4229975081890842e-08
    periodicity_b_to_a: 4.466275388415042e-08
    average_sagittal_velocity_mps: -0.5999999999999994
    average_lateral_velocity_mps: -0.09999999999999995
    average_sagittal_velocity_error_mps: 5.551115123125783e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_p0_10
step_cost:
  total: 3748.4700155240835
  torque: 3617.116323992916
  posture: 131.35369153116744
problem_key: 64c238f483e337b5
