problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.1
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
iterations: 13
solve_time_s: 3.0912714910009527
dynamics_time_s: 0.712573645010707
cost:
  total: 4774.17330512674
  torque: 4629.907614069722
  posture: 144.26569105701844
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.545031085015136e-07
    stance_foot_height_m: 1.2981971227177258e-07
    rod_closure_m: 1.1115319775711896e-10
    friction_cone_N: 1.3469669858350199e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 3.1975387607019456e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5654912702373401e-07
    average_torso_yaw_rad: 4.349862066854379e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.192580826797283e-12
    touchdown_foot_height_m: 5.351830090205567e-13
    impact_velocity_xy_mps: 9.455485006082398e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.440892098500626e-14
  worst_violation: 3.1975387607019456e-05
  forward_simulation:
    pelvis_deviation_m: 4.168380742353321e-07
    swing_foot_deviation_m: 1.8327455931141116e-06
    forward_sim_deviation_m: 1.8327455931141116e-06
    integrator_steps: 104
  forward_sim_deviation_m: 1.8327455931141116e-06
  periodicity_residual: 4.541810927349843e-09
  dynamics_residual_N: 0.16349567011688393
  pair:
    periodicity_a_to_b: 4.534439490555542e-09
    periodicity_b_to_a: 4.541810927349843e-09
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: -0.10000000000000003
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_p0_10_h_m0_10
step_cost:
  total: 4804.230764834717
  torque: 4657.35027308302
  posture: 146.88049175169692
problem_key: f1481bf0891991c0
