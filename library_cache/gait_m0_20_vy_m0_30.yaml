problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.3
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
iterations: 16
solve_time_s: 8.444040922993736
dynamics_time_s: 2.0551435569504974
cost:
  total: 3954.0632589887823
  torque: 3854.6723385931946
  posture: 99.39092039558763
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 6.665969828900664e-08
    stance_foot_height_m: 3.5791484546965346e-08
    rod_closure_m: 2.4576229940009853e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.415759947059389e-08
    average_torso_yaw_rad: 3.0735881330790516e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.44644687592246e-13
    touchdown_foot_height_m: 3.382016888764383e-13
    impact_velocity_xy_mps: 7.54893630244835e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1102230246251565e-16
  worst_violation: 3.0735881330790516e-07
  forward_simulation:
    pelvis_deviation_m: 1.0291877803141912e-07
    swing_foot_deviation_m: 1.2136938709980008e-06
    forward_sim_deviation_m: 1.2136938709980008e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.2136938709980008e-06
  periodicity_residual: 4.0786375943291375e-09
  dynamics_residual_N: 0.02593023626189961
  pair:
    periodicity_a_to_b: 4.0786375943291375e-09
    periodicity_b_to_a: 3.799422887418302e-09
    average_sagittal_velocity_mps: -0.20000000000000004
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_p0_30
step_cost:
  total: 3946.2254936568224
  torque: 3845.7691078406738
  posture: 100.45638581614864
problem_key: 5fbec9459d0d3585
