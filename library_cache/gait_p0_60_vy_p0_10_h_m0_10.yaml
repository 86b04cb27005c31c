problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.1
  step_height_m: -0.1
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
solve_time_s: 11.003021381999133
dynamics_time_s: 3.216646919012419
cost:
  total: 4477.371177351901
  torque: 4339.819340994976
  posture: 137.55183635692356
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0595338470486e-06
    stance_foot_height_m: 1.1980188075536025e-06
    rod_closure_m: 1.3487422290126005e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0004951943044214e-05
    average_torso_yaw_rad: 4.2765748835878886e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.9772928301689444e-10
    touchdown_foot_height_m: 2.0015281099183824e-11
    impact_velocity_xy_mps: 6.340816760541657e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5520917884259688e-12
  worst_violation: 1.0004951943044214e-05
  forward_simulation:
    pelvis_deviation_m: 4.837847381863113e-06
    swing_foot_deviation_m: 1.9941157386869617e-05
    forward_sim_deviation_m: 1.9941157386869617e-05
    integrator_steps: 102
  forward_sim_deviation_m: 1.9941157386869617e-05
  periodicity_residual: 2.3451044439681823e-08
  dynamics_residual_N: 0.37145779921982225
  pair:
    periodicity_a_to_b: 2.0632237918150054e-08
    periodicity_b_to_a: 2.3451044439681823e-08
    average_sagittal_velocity_mps: 0.6000000000000002
    average_lateral_velocity_mps: 0.09999999999999763
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.373101715136272e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_m0_10_h_m0_10
step_cost:
  total: 4446.13264794354
  torque: 4311.597845675703
  posture: 134.5348022678373
problem_key: 43b341297e00bc9a
