problem:
  speed_mps: -0.2
  lateral_speed_mps: 0.3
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
solve_time_s: 4.503103873998043
dynamics_time_s: 0.9249168609749177
cost:
  total: 4533.0997046215525
  torque: 4418.082444922822
  posture: 115.01725969873016
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0440447117954221e-07
    stance_foot_height_m: 8.037264245114306e-08
    rod_closure_m: 6.691480702869512e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.362584057123055e-08
    average_torso_yaw_rad: 3.3472520010076334e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.694961038770131e-11
    touchdown_foot_height_m: 1.2019399364682215e-11
    impact_velocity_xy_mps: 1.6525273337231194e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.007283228522283e-13
  worst_violation: 3.3472520010076334e-07
  forward_simulation:
    pelvis_deviation_m: 1.1970676966828923e-07
    swing_foot_deviation_m: 1.1948387551565144e-06
    forward_sim_deviation_m: 1.1948387551565144e-06
    integrator_steps: 109
  forward_sim_deviation_m: 1.1948387551565144e-06
  periodicity_residual: 4.1614466317341225e-09
  dynamics_residual_N: 0.042850329608768334
  pair:
    periodicity_a_to_b: 3.877552640085824e-09
    periodicity_b_to_a: 4.1614466317341225e-09
    average_sagittal_velocity_mps: -0.20000000000000012
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_m0_30_h_m0_10
step_cost:
  total: 4379.409216945067
  torque: 4267.823388021413
  posture: 111.58582892365361
problem_key: 04a9d99fcf0e37c4
