problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.0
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
iterations: 25
solve_time_s: 3.8590273540030466
dynamics_time_s: 1.5100157880369807
cost:
  total: 3874.380693048578
  torque: 3743.2622559229717
  posture: 131.11843712560628
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6318408099513793e-06
    stance_foot_height_m: 1.009904970629416e-06
    rod_closure_m: 1.8922441391566736e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.304913285962045e-05
    average_torso_yaw_rad: 4.979066786214154e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.706859405219909e-10
    touchdown_foot_height_m: 4.452251761710713e-11
    impact_velocity_xy_mps: 4.192024505300651e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 6.661338147750939e-16
    unit_quaternion: 2.1826984664130578e-12
  worst_violation: 1.304913285962045e-05
  forward_simulation:
    pelvis_deviation_m: 1.031161121643238e-05
    swing_foot_deviation_m: 0.0001574840773248351
    forward_sim_deviation_m: 0.0001574840773248351
    integrator_steps: 101
  forward_sim_deviation_m: 0.0001574840773248351
  periodicity_residual: 4.4302150118968875e-06
  dynamics_residual_N: 0.4410749368978486
initial_guess: warm-primal-dual
problem_key: 664d3f3488a2120a
