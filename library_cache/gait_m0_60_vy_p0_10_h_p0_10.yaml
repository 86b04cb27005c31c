problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.1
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
iterations: 13
solve_time_s: 10.975675877001777
dynamics_time_s: 3.3364792539941845
cost:
  total: 4649.38241699589
  torque: 4516.010519437512
  posture: 133.37189755837707
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7767918663591509e-06
    stance_foot_height_m: 1.6265698244907756e-06
    rod_closure_m: 3.91785048847737e-10
    friction_cone_N: 1.4949810237042075e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3060296277338806e-05
    average_torso_yaw_rad: 5.069757050204116e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.316881450399538e-10
    touchdown_foot_height_m: 2.909311680454607e-11
    impact_velocity_xy_mps: 1.0141887329950805e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.289724379688778e-13
  worst_violation: 1.3060296277338806e-05
  forward_simulation:
    pelvis_deviation_m: 2.245884721243126e-05
    swing_foot_deviation_m: 0.00024714687848000083
    forward_sim_deviation_m: 0.00024714687848000083
    integrator_steps: 101
  forward_sim_deviation_m: 0.00024714687848000083
  periodicity_residual: 6.345175651567558e-08
  dynamics_residual_N: 0.3229567341718713
  pair:
    periodicity_a_to_b: 6.345175651567558e-08
    periodicity_b_to_a: 2.5477793874628674e-08
    average_sagittal_velocity_mps: -0.599999999999998
    average_lateral_velocity_mps: 0.10000000000000138
    average_sagittal_velocity_error_mps: 1.9984014443252818e-15
    average_lateral_velocity_error_mps: 1.3739009929736312e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_m0_10_h_p0_10
step_cost:
  total: 4678.965623380456
  torque: 4543.233248309705
  posture: 135.73237507075055
problem_key: 9a029e234056514b
