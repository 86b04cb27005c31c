problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.1
  step_height_m: -0.05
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
iterations: 14
solve_time_s: 8.164006298000459
dynamics_time_s: 1.8585395580084878
cost:
  total: 4128.497234207713
  torque: 3988.5345331908266
  posture: 139.9627010168864
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7924798029894662e-07
    stance_foot_height_m: 1.7925015524666854e-07
    rod_closure_m: 7.065614759937944e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5395668602990239e-07
    average_torso_yaw_rad: 4.957361134571778e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.2154462502894744e-11
    touchdown_foot_height_m: 2.1234888847310174e-12
    impact_velocity_xy_mps: 1.2289655404451594e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.39648317751562e-14
  worst_violation: 4.957361134571778e-07
  forward_simulation:
    pelvis_deviation_m: 1.8098236746214452e-07
    swing_foot_deviation_m: 2.450303421507623e-06
    forward_sim_deviation_m: 2.450303421507623e-06
    integrator_steps: 98
  forward_sim_deviation_m: 2.450303421507623e-06
  periodicity_residual: 4.2196018346096764e-09
  dynamics_residual_N: 0.060949312554612334
  pair:
    periodicity_a_to_b: 4.076868176383641e-09
    periodicity_b_to_a: 4.2196018346096764e-09
    average_sagittal_velocity_mps: -0.7999999999999999
    average_lateral_velocity_mps: 0.09999999999999977
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.3592239273284576e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_80_vy_m0_10_h_m0_05
step_cost:
  total: 4116.570955243336
  torque: 3976.1394182400454
  posture: 140.4315370032914
problem_key: 6614439aa4efe32b
