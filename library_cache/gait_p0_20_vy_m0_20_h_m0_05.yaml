problem:
  speed_mps: 0.2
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
iterations: 16
solve_time_s: 4.044746642997779
dynamics_time_s: 0.9064703959957114
cost:
  total: 4154.424458482286
  torque: 4072.3732258289397
  posture: 82.05123265334674
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.045796843568425e-07
    stance_foot_height_m: 6.307951769951581e-08
    rod_closure_m: 4.1629588665159645e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 4.726129474570205e-08
    average_torso_yaw_rad: 2.2566568755385955e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.3234149334725504e-11
    touchdown_foot_height_m: 3.853507790640975e-12
    impact_velocity_xy_mps: 9.137289449373531e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.6629367034256575e-15
  worst_violation: 2.2566568755385955e-07
  forward_simulation:
    pelvis_deviation_m: 1.519230968340332e-07
    swing_foot_deviation_m: 1.0462320679810702e-06
    forward_sim_deviation_m: 1.0462320679810702e-06
    integrator_steps: 112
  forward_sim_deviation_m: 1.0462320679810702e-06
  periodicity_residual: 4.176245904652376e-09
  dynamics_residual_N: 0.04608352956324069
  pair:
    periodicity_a_to_b: 4.176245904652376e-09
    periodicity_b_to_a: 4.066876613251225e-09
    average_sagittal_velocity_mps: 0.20000000000000004
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_20_h_m0_05
step_cost:
  total: 4239.616752434519
  torque: 4156.513149525713
  posture: 83.10360290880648
problem_key: 3a93081329f6b21d
