problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.2
  step_height_m: 0.05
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
iterations: 11
solve_time_s: 9.331220918997133
dynamics_time_s: 2.49877784804994
cost:
  total: 4259.372905596035
  torque: 4178.813146394299
  posture: 80.55975920173631
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.071378726237194e-06
    stance_foot_height_m: 8.218286642533434e-07
    rod_closure_m: 2.1445989428769963e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.016119807619345e-05
    average_torso_yaw_rad: 3.1036008022030867e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2840694846033575e-11
    touchdown_foot_height_m: 1.3568104972883077e-12
    impact_velocity_xy_mps: 3.211103258293768e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.774758283725532e-15
  worst_violation: 1.016119807619345e-05
  forward_simulation:
    pelvis_deviation_m: 1.5558588227773174e-05
    swing_foot_deviation_m: 0.00014125235072777473
    forward_sim_deviation_m: 0.00014125235072777473
    integrator_steps: 100
  forward_sim_deviation_m: 0.00014125235072777473
  periodicity_residual: 1.817847516960569e-08
  dynamics_residual_N: 0.21670251594575518
  pair:
    periodicity_a_to_b: 1.7035222898975633e-08
    periodicity_b_to_a: 1.817847516960569e-08
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: 0.19999999999999998
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_20_h_p0_05
step_cost:
  total: 4347.073566428458
  torque: 4266.0364977586305
  posture: 81.037068669828
problem_key: 2f8150dbe02c206c
