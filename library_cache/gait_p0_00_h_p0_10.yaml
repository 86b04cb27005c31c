problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.0
  step_height_m: 0.1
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
iterations: 10
solve_time_s: 1.6916491959927953
dynamics_time_s: 0.4893362929869909
cost:
  total: 4554.107708411267
  torque: 4469.074340423716
  posture: 85.03336798755052
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.0557606904013657e-06
    stance_foot_height_m: 1.3874578660075243e-06
    rod_closure_m: 2.8413360553258826e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0924890114993075e-05
    average_torso_yaw_rad: 3.437554435932943e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3966314985267828e-11
    touchdown_foot_height_m: 1.6367324162658292e-12
    impact_velocity_xy_mps: 1.7858362900448344e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.469446951953614e-17
    unit_quaternion: 1.6209256159527285e-14
  worst_violation: 1.0924890114993075e-05
  forward_simulation:
    pelvis_deviation_m: 1.8116851590883976e-05
    swing_foot_deviation_m: 0.00012646880598562587
    forward_sim_deviation_m: 0.00012646880598562587
    integrator_steps: 102
  forward_sim_deviation_m: 0.00012646880598562587
  periodicity_residual: 1.9630295167161194e-08
  dynamics_residual_N: 0.23961490891963066
initial_guess: warm-primal-dual
problem_key: 3ef7e34ed53ef7d0
