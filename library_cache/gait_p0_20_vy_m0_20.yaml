problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.2
  step_height_m: 0.0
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
solve_time_s: 5.452798983998946
dynamics_time_s: 1.4154917010528152
cost:
  total: 3857.4845320806753
  torque: 3785.050189486731
  posture: 72.43434259394374
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.730377102467708e-06
    stance_foot_height_m: 5.948708717354312e-07
    rod_closure_m: 1.437790997371735e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.440678261874106e-06
    average_torso_yaw_rad: 2.54745587227362e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.379730685910655e-10
    touchdown_foot_height_m: 4.048745366747042e-11
    impact_velocity_xy_mps: 1.227559130734246e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.356581762010592e-11
  worst_violation: 9.440678261874106e-06
  forward_simulation:
    pelvis_deviation_m: 1.1188175701848567e-05
    swing_foot_deviation_m: 7.907650990008469e-05
    forward_sim_deviation_m: 7.907650990008469e-05
    integrator_steps: 100
  forward_sim_deviation_m: 7.907650990008469e-05
  periodicity_residual: 2.7098956634219462e-08
  dynamics_residual_N: 0.2661060938975126
  pair:
    periodicity_a_to_b: 2.7098956634219462e-08
    periodicity_b_to_a: 1.4943606685413613e-08
    average_sagittal_velocity_mps: 0.20000000000000176
    average_lateral_velocity_mps: -0.19999999999999885
    average_sagittal_velocity_error_mps: 1.7486012637846216e-15
    average_lateral_velocity_error_mps: 1.1657341758564144e-15
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_20
step_cost:
  total: 3852.030633105707
  torque: 3779.1202435966616
  posture: 72.91038950904542
problem_key: c76735fc1bfd1251
