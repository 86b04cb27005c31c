problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.2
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
solve_time_s: 5.196817120006017
dynamics_time_s: 1.4074769260041649
cost:
  total: 3827.028396570091
  torque: 3737.223126054112
  posture: 89.80527051597915
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.365448865865316e-06
    stance_foot_height_m: 4.065297653718658e-07
    rod_closure_m: 1.1199063898459372e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.066573048886779e-06
    average_torso_yaw_rad: 3.203274678365356e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5770975330081193e-10
    touchdown_foot_height_m: 1.8682777547240903e-11
    impact_velocity_xy_mps: 7.237009498617386e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2077450151082303e-11
  worst_violation: 8.066573048886779e-06
  forward_simulation:
    pelvis_deviation_m: 5.966405944926064e-06
    swing_foot_deviation_m: 3.6260540748589645e-05
    forward_sim_deviation_m: 3.6260540748589645e-05
    integrator_steps: 100
  forward_sim_deviation_m: 3.6260540748589645e-05
  periodicity_residual: 3.408471616062059e-08
  dynamics_residual_N: 0.3282222223558122
  pair:
    periodicity_a_to_b: 1.9308412424479116e-08
    periodicity_b_to_a: 3.408471616062059e-08
    average_sagittal_velocity_mps: 0.3999999999999955
    average_lateral_velocity_mps: 0.1999999999999986
    average_sagittal_velocity_error_mps: 4.496403249731884e-15
    average_lateral_velocity_error_mps: 1.4155343563970746e-15
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_20
step_cost:
  total: 3841.538370051739
  torque: 3753.419249912868
  posture: 88.11912013887107
problem_key: 71dd7c1d9bd4148b
