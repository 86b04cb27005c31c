problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.3
  step_height_m: 0.1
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
iterations: 10
solve_time_s: 4.161073481998756
dynamics_time_s: 1.0426708780505578
cost:
  total: 4848.669242931062
  torque: 4728.266507770677
  posture: 120.40273516038468
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.64120615340358e-08
    stance_foot_height_m: 8.312852660397052e-08
    rod_closure_m: 1.1293743717999405e-10
    friction_cone_N: 8.219201160117811e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.944653368997711e-08
    average_torso_yaw_rad: 3.8945727402533905e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8422566064885682e-12
    touchdown_foot_height_m: 6.962486143180513e-13
    impact_velocity_xy_mps: 3.789215946223279e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.881784197001252e-16
  worst_violation: 3.8945727402533905e-07
  forward_simulation:
    pelvis_deviation_m: 1.0898537729553366e-07
    swing_foot_deviation_m: 3.447530405546304e-06
    forward_sim_deviation_m: 3.447530405546304e-06
    integrator_steps: 112
  forward_sim_deviation_m: 3.447530405546304e-06
  periodicity_residual: 4.109661944085019e-09
  dynamics_residual_N: 0.06901668690636598
  pair:
    periodicity_a_to_b: 4.109661944085019e-09
    periodicity_b_to_a: 3.757577138330248e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_30_h_p0_10
step_cost:
  total: 5029.945205978257
  torque: 4907.748713936334
  posture: 122.19649204192288
problem_key: 4525d08eb9102a33
