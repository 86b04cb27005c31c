problem:
  speed_mps: 0.2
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
solve_time_s: 2.5709254520043032
dynamics_time_s: 0.7162516340031289
cost:
  total: 3857.484532081795
  torque: 3785.0501895416537
  posture: 72.4343425401413
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.349656699346392e-06
    stance_foot_height_m: 3.8926831909952275e-07
    rod_closure_m: 1.1196032989602145e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.652910098106417e-06
    average_torso_yaw_rad: 2.569151493663543e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.355160677244502e-11
    touchdown_foot_height_m: 1.3027329215375971e-11
    impact_velocity_xy_mps: 2.597912093782462e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.370837025646779e-11
  worst_violation: 7.652910098106417e-06
  forward_simulation:
    pelvis_deviation_m: 9.602414490362162e-06
    swing_foot_deviation_m: 6.141085353576032e-05
    forward_sim_deviation_m: 6.141085353576032e-05
    integrator_steps: 100
  forward_sim_deviation_m: 6.141085353576032e-05
  periodicity_residual: 2.7098957189330974e-08
  dynamics_residual_N: 0.2847931230582539
  pair:
    periodicity_a_to_b: 1.494360568621289e-08
    periodicity_b_to_a: 2.7098957189330974e-08
    average_sagittal_velocity_mps: 0.20000000000000176
    average_lateral_velocity_mps: 0.19999999999999885
    average_sagittal_velocity_error_mps: 1.7486012637846216e-15
    average_lateral_velocity_error_mps: 1.1657341758564144e-15
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_20
step_cost:
  total: 3862.9384305985186
  torque: 3790.980134987807
  posture: 71.95829561071167
problem_key: 7126cc148ebfc72d
