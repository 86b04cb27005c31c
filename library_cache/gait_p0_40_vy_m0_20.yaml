problem:
  speed_mps: 0.4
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
solve_time_s: 10.567945995004266
dynamics_time_s: 2.848817791964393
cost:
  total: 3827.0283965825893
  torque: 3737.223125936922
  posture: 89.80527064566782
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.2849426291198247e-06
    stance_foot_height_m: 6.168840538667286e-07
    rod_closure_m: 1.5178580614616521e-10
    friction_cone_N: 1.0557473515723876e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.760608603095896e-06
    average_torso_yaw_rad: 3.2165525547060963e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.455972146167927e-11
    touchdown_foot_height_m: 1.0002838835010408e-11
    impact_velocity_xy_mps: 4.1471248657387605e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2072565169773952e-11
  worst_violation: 9.760608603095896e-06
  forward_simulation:
    pelvis_deviation_m: 1.0677384946966664e-05
    swing_foot_deviation_m: 6.38826882526598e-05
    forward_sim_deviation_m: 6.38826882526598e-05
    integrator_steps: 100
  forward_sim_deviation_m: 6.38826882526598e-05
  periodicity_residual: 3.408469773091838e-08
  dynamics_residual_N: 0.46784518402325403
  pair:
    periodicity_a_to_b: 3.408469773091838e-08
    periodicity_b_to_a: 1.9308408649720832e-08
    average_sagittal_velocity_mps: 0.39999999999999564
    average_lateral_velocity_mps: -0.1999999999999986
    average_sagittal_velocity_error_mps: 4.385380947269368e-15
    average_lateral_velocity_error_mps: 1.4155343563970746e-15
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_20
step_cost:
  total: 3812.5184231781254
  torque: 3721.0270020675002
  posture: 91.49142111062537
problem_key: 5545386b2f4a13c3
