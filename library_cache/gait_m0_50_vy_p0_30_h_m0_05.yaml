problem:
  speed_mps: -0.5
  lateral_speed_mps: 0.3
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
iterations: 27
solve_time_s: 6.1626260170014575
dynamics_time_s: 1.4378483360633254
cost:
  total: 4092.987519975659
  torque: 3935.176663930085
  posture: 157.8108560455742
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0571228700045898e-07
    stance_foot_height_m: 1.0571329415315356e-07
    rod_closure_m: 5.299793937041386e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0349038115068788e-07
    average_torso_yaw_rad: 2.411705576031969e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3325308669806682e-11
    touchdown_foot_height_m: 1.6518661438702509e-12
    impact_velocity_xy_mps: 1.0478104928851595e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1168843627729075e-13
  worst_violation: 2.411705576031969e-07
  forward_simulation:
    pelvis_deviation_m: 1.3051885858647698e-07
    swing_foot_deviation_m: 1.872525553213865e-06
    forward_sim_deviation_m: 1.872525553213865e-06
    integrator_steps: 108
  forward_sim_deviation_m: 1.872525553213865e-06
  periodicity_residual: 4.34262223923676e-09
  dynamics_residual_N: 0.058723279142878226
  pair:
    periodicity_a_to_b: 3.98689981029321e-09
    periodicity_b_to_a: 4.34262223923676e-09
    average_sagittal_velocity_mps: -0.49999999999999584
    average_lateral_velocity_mps: 0.3000000000000014
    average_sagittal_velocity_error_mps: 4.163336342344337e-15
    average_lateral_velocity_error_mps: 1.3877787807814457e-15
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_m0_30_h_m0_05
step_cost:
  total: 4031.351860460693
  torque: 3871.5567440757904
  posture: 159.79511638490254
problem_key: 8564c5e1dde3096f
