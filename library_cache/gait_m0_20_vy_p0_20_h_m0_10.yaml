problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.2
  step_height_m: -0.1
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
solve_time_s: 4.8892002049979055
dynamics_time_s: 1.1663137759896927
cost:
  total: 4394.72248443227
  torque: 4309.893315881862
  posture: 84.82916855040881
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0642704009744541e-07
    stance_foot_height_m: 8.377960174915655e-08
    rod_closure_m: 6.306721811455418e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.150470436432347e-08
    average_torso_yaw_rad: 2.9592444491816777e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.5436158626494767e-10
    touchdown_foot_height_m: 2.8326174739135013e-11
    impact_velocity_xy_mps: 5.5793036857210154e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 7.362999099314038e-13
  worst_violation: 2.9592444491816777e-07
  forward_simulation:
    pelvis_deviation_m: 1.172857792230723e-07
    swing_foot_deviation_m: 1.200502851026588e-06
    forward_sim_deviation_m: 1.200502851026588e-06
    integrator_steps: 108
  forward_sim_deviation_m: 1.200502851026588e-06
  periodicity_residual: 4.207905301978343e-09
  dynamics_residual_N: 0.03866517184417262
  pair:
    periodicity_a_to_b: 4.001381725959874e-09
    periodicity_b_to_a: 4.207905301978343e-09
    average_sagittal_velocity_mps: -0.20000000000000012
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_20_h_m0_10
step_cost:
  total: 4312.655285513163
  torque: 4230.031148915801
  posture: 82.62413659736202
problem_key: 0664fd046412de5e
