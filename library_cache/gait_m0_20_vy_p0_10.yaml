problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.1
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
iterations: 17
solve_time_s: 10.061506555997767
dynamics_time_s: 2.363864749961067
cost:
  total: 3727.4845602359774
  torque: 3661.1014976571523
  posture: 66.38306257882488
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.71264583587783e-08
    stance_foot_height_m: 4.6601649865418704e-08
    rod_closure_m: 3.496658518287177e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 4.921651992293736e-08
    average_torso_yaw_rad: 2.7795407774140613e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.91156280597222e-12
    touchdown_foot_height_m: 3.9017400421670345e-13
    impact_velocity_xy_mps: 1.3592087958619326e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.089262344881718e-13
  worst_violation: 2.7795407774140613e-07
  forward_simulation:
    pelvis_deviation_m: 8.989958001291735e-08
    swing_foot_deviation_m: 1.512102386617975e-06
    forward_sim_deviation_m: 1.512102386617975e-06
    integrator_steps: 110
  forward_sim_deviation_m: 1.512102386617975e-06
  periodicity_residual: 4.322206814677543e-09
  dynamics_residual_N: 0.030211141031581512
  pair:
    periodicity_a_to_b: 4.23289348017164e-09
    periodicity_b_to_a: 4.322206814677543e-09
    average_sagittal_velocity_mps: -0.19999999999999968
    average_lateral_velocity_mps: 0.10000000000000034
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 3.3306690738754696e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_20_vy_m0_10
step_cost:
  total: 3736.7584785863064
  torque: 3670.7462472077736
  posture: 66.01223137853282
problem_key: 37818c1f36fd7a17
