problem:
  speed_mps: 0.8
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
iterations: 9
solve_time_s: 0.9628126399984467
dynamics_time_s: 0.25995531700755237
cost:
  total: 4000.3029507964275
  torque: 3870.451729568167
  posture: 129.85122122826056
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.139525371022688e-06
    stance_foot_height_m: 1.042241475845973e-06
    rod_closure_m: 1.2578849073463516e-10
    friction_cone_N: 4.1259841503469335e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.51502240163293e-06
    average_torso_yaw_rad: 5.905478697113692e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.168115628937035e-11
    touchdown_foot_height_m: 3.761525813050781e-12
    impact_velocity_xy_mps: 8.760252722880835e-13
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    unit_quaternion: 2.886579864025407e-15
  worst_violation: 9.51502240163293e-06
  forward_simulation:
    pelvis_deviation_m: 8.10540906295649e-06
    swing_foot_deviation_m: 4.512994621706301e-05
    forward_sim_deviation_m: 4.512994621706301e-05
    integrator_steps: 101
  forward_sim_deviation_m: 4.512994621706301e-05
  periodicity_residual: 2.4950928878553214e-08
  dynamics_residual_N: 0.5358388679199138
initial_guess: warm-primal-dual
problem_key: f725eec18dd579d3
