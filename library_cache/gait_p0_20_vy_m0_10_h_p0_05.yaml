problem:
  speed_mps: 0.2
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
solve_time_s: 3.5513710610030103
dynamics_time_s: 0.8245700110201142
cost:
  total: 4184.665995899593
  torque: 4108.525665180019
  posture: 76.14033071957434
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.775843923780613e-08
    stance_foot_height_m: 6.186750883124814e-08
    rod_closure_m: 5.18530773874204e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.567393711564144e-08
    average_torso_yaw_rad: 3.0144199483474405e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.933625909791986e-13
    touchdown_foot_height_m: 5.862810237289295e-13
    impact_velocity_xy_mps: 1.615018074786409e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7319479184152442e-14
  worst_violation: 3.0144199483474405e-07
  forward_simulation:
    pelvis_deviation_m: 9.847554610318366e-08
    swing_foot_deviation_m: 2.4439087814701516e-06
    forward_sim_deviation_m: 2.4439087814701516e-06
    integrator_steps: 111
  forward_sim_deviation_m: 2.4439087814701516e-06
  periodicity_residual: 4.1180248100403105e-09
  dynamics_residual_N: 0.038407947779603546
  pair:
    periodicity_a_to_b: 4.0906338316659685e-09
    periodicity_b_to_a: 4.1180248100403105e-09
    average_sagittal_velocity_mps: 0.2000000000000001
    average_lateral_velocity_mps: -0.09999999999999998
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_p0_10_h_p0_05
step_cost:
  total: 4150.401004418118
  torque: 4074.8674673280343
  posture: 75.53353709008366
problem_key: 94b798b17b4a2b3d
