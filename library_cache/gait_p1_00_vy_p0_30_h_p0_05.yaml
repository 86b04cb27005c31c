problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.3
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
iterations: 16
solve_time_s: 4.042912641998555
dynamics_time_s: 0.9969926689736894
cost:
  total: 4698.250665518504
  torque: 4511.74124189348
  posture: 186.50942362502377
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6911610919989606e-07
    stance_foot_height_m: 1.6911610355163642e-07
    rod_closure_m: 1.0765799363099404e-10
    friction_cone_N: 4.504177323975576e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.2223330069887508e-07
    average_torso_yaw_rad: 5.479954709843374e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.978440388909791e-17
    touchdown_foot_height_m: 6.536438057480609e-15
    impact_velocity_xy_mps: 1.5242249628254212e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.9968028886505635e-14
  worst_violation: 5.479954709843374e-07
  forward_simulation:
    pelvis_deviation_m: 9.471720551620236e-07
    swing_foot_deviation_m: 7.319981513668293e-06
    forward_sim_deviation_m: 7.319981513668293e-06
    integrator_steps: 103
  forward_sim_deviation_m: 7.319981513668293e-06
  periodicity_residual: 3.928856351365084e-09
  dynamics_residual_N: 0.1316867053701145
  pair:
    periodicity_a_to_b: 3.928856351365084e-09
    periodicity_b_to_a: 3.749955457266196e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_30_h_p0_05
step_cost:
  total: 4737.768261041451
  torque: 4554.892691353987
  posture: 182.8755696874642
problem_key: e63dddacf558932f
