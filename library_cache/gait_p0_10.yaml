problem:
  speed_mps: 0.1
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
solve_time_s: 1.266199105004489
dynamics_time_s: 0.34253970700956415
cost:
  total: 3701.4089985061105
  torque: 3628.3752235431493
  posture: 73.03377496296125
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1367174259101507e-06
    stance_foot_height_m: 3.4011337841227673e-07
    rod_closure_m: 1.280929806668496e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.997456954629856e-06
    average_torso_yaw_rad: 2.5028063683661065e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4297798638471795e-11
    touchdown_foot_height_m: 4.283615129274665e-12
    impact_velocity_xy_mps: 7.381514843807224e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.3306690738754696e-16
    unit_quaternion: 9.625411578895182e-12
  worst_violation: 8.997456954629856e-06
  forward_simulation:
    pelvis_deviation_m: 9.60767568501545e-06
    swing_foot_deviation_m: 5.3006934466275444e-05
    forward_sim_deviation_m: 5.3006934466275444e-05
    integrator_steps: 100
  forward_sim_deviation_m: 5.3006934466275444e-05
  periodicity_residual: 1.843985453220398e-08
  dynamics_residual_N: 0.22999092724976578
initial_guess: warm-primal-dual
problem_key: f01eb35513a754a3
