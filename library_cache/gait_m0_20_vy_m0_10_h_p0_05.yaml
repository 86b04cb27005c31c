problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.1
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
solve_time_s: 5.2388894020041334
dynamics_time_s: 1.247588892969361
cost:
  total: 4156.871945604733
  torque: 4081.1444010907226
  posture: 75.72754451401069
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.960767271248837e-08
    stance_foot_height_m: 7.369725740780098e-08
    rod_closure_m: 5.671663139139582e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.785125852866564e-08
    average_torso_yaw_rad: 2.822618129753557e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.94417982818934e-11
    touchdown_foot_height_m: 8.19024015275005e-12
    impact_velocity_xy_mps: 1.5159551999127663e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.459100169806334e-14
  worst_violation: 2.822618129753557e-07
  forward_simulation:
    pelvis_deviation_m: 5.799621410792967e-08
    swing_foot_deviation_m: 2.055598531062904e-06
    forward_sim_deviation_m: 2.055598531062904e-06
    integrator_steps: 114
  forward_sim_deviation_m: 2.055598531062904e-06
  periodicity_residual: 4.0520456989767695e-09
  dynamics_residual_N: 0.043456375767059185
  pair:
    periodicity_a_to_b: 4.0520456989767695e-09
    periodicity_b_to_a: 4.0150154312357245e-09
    average_sagittal_velocity_mps: -0.20000000000000046
    average_lateral_velocity_mps: -0.09999999999999988
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 1.249000902703301e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_p0_10_h_p0_05
step_cost:
  total: 4122.66473464076
  torque: 4047.3430962804537
  posture: 75.32163836030642
problem_key: ce41ae1c4648821c
