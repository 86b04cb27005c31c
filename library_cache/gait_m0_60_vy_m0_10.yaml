problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.1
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
iterations: 17
solve_time_s: 4.299196772000869
dynamics_time_s: 0.9699793040344957
cost:
  total: 3762.5194521894255
  torque: 3629.5005937497062
  posture: 133.01885843971937
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1580429379320911e-07
    stance_foot_height_m: 8.409536190329137e-08
    rod_closure_m: 5.4181770181571665e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.0628488812098025e-07
    average_torso_yaw_rad: 4.6165459380645424e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.89228814624237e-13
    touchdown_foot_height_m: 6.157782617144392e-13
    impact_velocity_xy_mps: 5.778648393128805e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2656542480726785e-14
  worst_violation: 4.6165459380645424e-07
  forward_simulation:
    pelvis_deviation_m: 2.524504717935471e-07
    swing_foot_deviation_m: 4.047853915184979e-06
    forward_sim_deviation_m: 4.047853915184979e-06
    integrator_steps: 102
  forward_sim_deviation_m: 4.047853915184979e-06
  periodicity_residual: 4.0827672354026845e-09
  dynamics_residual_N: 0.1507091197674093
  pair:
    periodicity_a_to_b: 4.0827672354026845e-09
    periodicity_b_to_a: 3.967405681759573e-09
    average_sagittal_velocity_mps: -0.6
    average_lateral_velocity_mps: -0.10000000000000002
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_p0_10
step_cost:
  total: 3740.7251479679353
  torque: 3609.255520671018
  posture: 131.46962729691708
problem_key: f6771efa2e6ae62e
