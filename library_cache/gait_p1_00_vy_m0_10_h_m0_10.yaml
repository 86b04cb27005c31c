problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.1
  step_height_m: -0.1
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
iterations: 10
solve_time_s: 9.656340304005425
dynamics_time_s: 2.653177040971059
cost:
  total: 4784.47164910969
  torque: 4642.7851154675955
  posture: 141.68653364209325
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.2816004506404086e-06
    stance_foot_height_m: 1.734138162123866e-06
    rod_closure_m: 1.9346568791434038e-10
    friction_cone_N: 2.80000079025218e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0509960609005183e-05
    average_torso_yaw_rad: 5.207206719959855e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.1634393701039105e-10
    touchdown_foot_height_m: 3.244904345223176e-11
    impact_velocity_xy_mps: 6.603820199013732e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.109934366638754e-11
  worst_violation: 1.0509960609005183e-05
  forward_simulation:
    pelvis_deviation_m: 7.2825029330488404e-06
    swing_foot_deviation_m: 5.3357692801939804e-05
    forward_sim_deviation_m: 5.3357692801939804e-05
    integrator_steps: 103
  forward_sim_deviation_m: 5.3357692801939804e-05
  periodicity_residual: 3.029352546590758e-08
  dynamics_residual_N: 0.519036028521823
  pair:
    periodicity_a_to_b: 3.029352546590758e-08
    periodicity_b_to_a: 2.5046865914646332e-08
    average_sagittal_velocity_mps: 0.9999999999999983
    average_lateral_velocity_mps: -0.10000000000000189
    average_sagittal_velocity_error_mps: 1.6653345369377348e-15
    average_lateral_velocity_error_mps: 1.887379141862766e-15
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_p0_10_h_m0_10
step_cost:
  total: 4815.230496886397
  torque: 4670.593818077461
  posture: 144.63667880893647
problem_key: 9103c8a4b456a18f
