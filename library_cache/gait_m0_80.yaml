problem:
  speed_mps: -0.8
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
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
  lift_off_pitch_rate: true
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
    warm_start_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 27
solve_time_s: 5.6051658210017195
dynamics_time_s: 1.7484381169961125
cost:
  total: 3874.874467419743
  torque: 3743.6149356552696
  posture: 131.259531764473
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7377879118207762e-06
    stance_foot_height_m: 1.0117792035232998e-06
    rod_closure_m: 1.703998053770306e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 5.224371428663721e-06
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0670300875431746e-05
    average_torso_yaw_rad: 4.909974230383855e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.683637956091577e-13
    touchdown_foot_height_m: 5.124858870608762e-13
    impact_velocity_xy_mps: 4.830441602265978e-13
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    unit_quaternion: 2.6645352591003757e-15
  worst_violation: 1.0670300875431746e-05
  forward_simulation:
    pelvis_deviation_m: 1.0016957268479713e-05
    swing_foot_deviation_m: 0.0001548320582581642
    forward_sim_deviation_m: 0.0001548320582581642
    integrator_steps: 221
  forward_sim_deviation_m: 0.0001548320582581642
  periodicity_residual: 2.6463544300359132e-08
  dynamics_residual_N: 0.4487601057330366
initial_guess: warm-primal-dual
problem_key: 12bdf5f5bb8c6a2d
