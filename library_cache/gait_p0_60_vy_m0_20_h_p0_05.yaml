problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.2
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
iterations: 17
solve_time_s: 5.9382152179969125
dynamics_time_s: 1.5901995390086086
cost:
  total: 4327.917220017314
  torque: 4177.113074417302
  posture: 150.80414560001248
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.757677489619088e-08
    stance_foot_height_m: 9.70699307531464e-08
    rod_closure_m: 7.016798253545176e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3399730207215706e-07
    average_torso_yaw_rad: 3.9986094790530127e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.334529811964743e-12
    touchdown_foot_height_m: 2.856131997575062e-12
    impact_velocity_xy_mps: 4.4144243815935624e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.4848122731336844e-12
  worst_violation: 3.9986094790530127e-07
  forward_simulation:
    pelvis_deviation_m: 2.873847903266668e-07
    swing_foot_deviation_m: 4.323890808190968e-06
    forward_sim_deviation_m: 4.323890808190968e-06
    integrator_steps: 110
  forward_sim_deviation_m: 4.323890808190968e-06
  periodicity_residual: 4.109209639224787e-09
  dynamics_residual_N: 0.0764229400853651
  pair:
    periodicity_a_to_b: 3.963734673817498e-09
    periodicity_b_to_a: 4.109209639224787e-09
    average_sagittal_velocity_mps: 0.6000000000000005
    average_lateral_velocity_mps: -0.19999999999999782
    average_sagittal_velocity_error_mps: 5.551115123125783e-16
    average_lateral_velocity_error_mps: 2.192690473634684e-15
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_20_h_p0_05
step_cost:
  total: 4305.398984002463
  torque: 4151.257829871212
  posture: 154.14115413125097
problem_key: 717d749c1b1ce8ff
