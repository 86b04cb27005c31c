problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.3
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
iterations: 19
solve_time_s: 10.570258491999994
dynamics_time_s: 3.4982586999467458
cost:
  total: 4240.649513561655
  torque: 4132.490081642833
  posture: 108.15943191882266
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.531148416961339e-06
    stance_foot_height_m: 7.690306190327734e-07
    rod_closure_m: 1.3082723793189643e-10
    friction_cone_N: 9.905782646110061e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.828145804451139e-06
    average_torso_yaw_rad: 2.603894363309759e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.9359815891249266e-11
    touchdown_foot_height_m: 3.950367810645616e-12
    impact_velocity_xy_mps: 5.553708101041499e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.006972283335017e-12
  worst_violation: 9.828145804451139e-06
  forward_simulation:
    pelvis_deviation_m: 9.698636099008542e-06
    swing_foot_deviation_m: 7.021849696901444e-05
    forward_sim_deviation_m: 7.021849696901444e-05
    integrator_steps: 100
  forward_sim_deviation_m: 7.021849696901444e-05
  periodicity_residual: 3.56048401872755e-08
  dynamics_residual_N: 0.3084153170320878
  pair:
    periodicity_a_to_b: 3.56048401872755e-08
    periodicity_b_to_a: 1.7024962883915862e-08
    average_sagittal_velocity_mps: 0.400000000000002
    average_lateral_velocity_mps: -0.3000000000000004
    average_sagittal_velocity_error_mps: 1.9984014443252818e-15
    average_lateral_velocity_error_mps: 3.885780586188048e-16
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_30_h_m0_05
step_cost:
  total: 4368.049070868916
  torque: 4256.284863701385
  posture: 111.7642071675313
problem_key: 73e2ef65e22b236f
