problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.3
  step_height_m: -0.05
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
iterations: 12
solve_time_s: 2.8152090290022898
dynamics_time_s: 0.7775742320227437
cost:
  total: 4552.893295641852
  torque: 4375.654570677096
  posture: 177.23872496475718
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.4267756631317647e-06
    stance_foot_height_m: 1.3245835048109056e-06
    rod_closure_m: 1.604296695489893e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0198003480892503e-05
    average_torso_yaw_rad: 5.501858512952772e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.885032797550126e-11
    touchdown_foot_height_m: 1.8323884076743013e-12
    impact_velocity_xy_mps: 7.355893671956437e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.0339285811132868e-13
  worst_violation: 1.0198003480892503e-05
  forward_simulation:
    pelvis_deviation_m: 5.323347166069835e-06
    swing_foot_deviation_m: 1.8891642091294443e-05
    forward_sim_deviation_m: 1.8891642091294443e-05
    integrator_steps: 102
  forward_sim_deviation_m: 1.8891642091294443e-05
  periodicity_residual: 3.232295675559271e-08
  dynamics_residual_N: 0.6359501672126164
  pair:
    periodicity_a_to_b: 2.2250659537093043e-08
    periodicity_b_to_a: 3.232295675559271e-08
    average_sagittal_velocity_mps: 1.0
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_30_h_m0_05
step_cost:
  total: 4462.711857595671
  torque: 4293.484391465115
  posture: 169.22746613055642
problem_key: d0dc78ae38c141d2
