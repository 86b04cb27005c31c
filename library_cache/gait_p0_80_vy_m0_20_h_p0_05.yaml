problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.2
  step_height_m: 0.05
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
solve_time_s: 3.480334371000936
dynamics_time_s: 1.0359327009791741
cost:
  total: 4479.6818414303325
  torque: 4325.473980519124
  posture: 154.2078609112083
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.468527294186007e-06
    stance_foot_height_m: 1.4917150865934037e-06
    rod_closure_m: 2.006391719433509e-10
    friction_cone_N: 5.017306053895666e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1257881970223063e-05
    average_torso_yaw_rad: 5.868263959149262e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.6778149342056819e-10
    touchdown_foot_height_m: 1.707052554866806e-11
    impact_velocity_xy_mps: 5.773825861865589e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.79296635503124e-14
  worst_violation: 1.1257881970223063e-05
  forward_simulation:
    pelvis_deviation_m: 1.1379960664533043e-05
    swing_foot_deviation_m: 7.322247785516422e-05
    forward_sim_deviation_m: 7.322247785516422e-05
    integrator_steps: 101
  forward_sim_deviation_m: 7.322247785516422e-05
  periodicity_residual: 2.92099961995973e-08
  dynamics_residual_N: 0.6292536821474393
  pair:
    periodicity_a_to_b: 2.92099961995973e-08
    periodicity_b_to_a: 2.056645032055826e-08
    average_sagittal_velocity_mps: 0.8000000000000003
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_20_h_p0_05
step_cost:
  total: 4460.117473480993
  torque: 4302.253314540474
  posture: 157.8641589405192
problem_key: a9e92d774d32796b
