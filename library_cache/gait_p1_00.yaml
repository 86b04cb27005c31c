problem:
  speed_mps: 1.0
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
iterations: 22
solve_time_s: 3.098224572997424
dynamics_time_s: 0.8854451199695177
cost:
  total: 4189.86047402284
  torque: 4055.930187993491
  posture: 133.93028602934947
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.3988285747927884e-06
    stance_foot_height_m: 1.1686907863406315e-06
    rod_closure_m: 1.4497048006489877e-10
    friction_cone_N: 1.7711608016857412e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.678993609701328e-06
    average_torso_yaw_rad: 6.479291948368465e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.159379415174703e-11
    touchdown_foot_height_m: 9.49738204747419e-12
    impact_velocity_xy_mps: 1.7085901107567053e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    unit_quaternion: 2.398081733190338e-14
  worst_violation: 9.678993609701328e-06
  forward_simulation:
    pelvis_deviation_m: 8.571231271998813e-06
    swing_foot_deviation_m: 5.093829577708498e-05
    forward_sim_deviation_m: 5.093829577708498e-05
    integrator_steps: 220
  forward_sim_deviation_m: 5.093829577708498e-05
  periodicity_residual: 1.6766680932533973e-08
  dynamics_residual_N: 0.6149019249851015
initial_guess: warm-primal-dual
problem_key: 8416948256418b64
