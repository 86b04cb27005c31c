problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.3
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
iterations: 16
solve_time_s: 11.937741308000113
dynamics_time_s: 3.3584813330235193
cost:
  total: 4737.020402717946
  torque: 4625.582536896937
  posture: 111.43786582100901
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.7482372629016325e-06
    stance_foot_height_m: 1.3650813828688935e-06
    rod_closure_m: 2.7270097291420825e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.400077249170674e-05
    average_torso_yaw_rad: 3.202872816119619e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.147757949466983e-11
    touchdown_foot_height_m: 3.180608554309572e-12
    impact_velocity_xy_mps: 9.025696856568288e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.943956686380261e-13
  worst_violation: 1.400077249170674e-05
  forward_simulation:
    pelvis_deviation_m: 2.5208102119576907e-05
    swing_foot_deviation_m: 0.00021513307956098286
    forward_sim_deviation_m: 0.00021513307956098286
    integrator_steps: 101
  forward_sim_deviation_m: 0.00021513307956098286
  periodicity_residual: 3.672852177949437e-08
  dynamics_residual_N: 0.23645223861059605
  pair:
    periodicity_a_to_b: 3.672852177949437e-08
    periodicity_b_to_a: 2.6784185980233133e-08
    average_sagittal_velocity_mps: -0.400000000000001
    average_lateral_velocity_mps: -0.29999999999999954
    average_sagittal_velocity_error_mps: 9.992007221626409e-16
    average_lateral_velocity_error_mps: 4.440892098500626e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_30_h_p0_10
step_cost:
  total: 4609.654146700151
  torque: 4501.714715126187
  posture: 107.93943157396328
problem_key: 754b874c8a27122b
