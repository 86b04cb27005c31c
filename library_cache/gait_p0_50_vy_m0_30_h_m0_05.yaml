problem:
  speed_mps: 0.5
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
iterations: 11
solve_time_s: 4.185357615002431
dynamics_time_s: 1.302352759958012
cost:
  total: 4216.6225897811055
  torque: 4064.4497852997397
  posture: 152.1728044813663
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.329348714720126e-06
    stance_foot_height_m: 6.637068522830081e-07
    rod_closure_m: 1.3272227761262911e-10
    friction_cone_N: 7.700670324270974e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0134002028042674e-05
    average_torso_yaw_rad: 2.8218421134539127e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.40866672203495e-11
    touchdown_foot_height_m: 5.710903971944958e-12
    impact_velocity_xy_mps: 4.459975444515152e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.197442310920451e-13
  worst_violation: 1.0134002028042674e-05
  forward_simulation:
    pelvis_deviation_m: 9.037008088621903e-06
    swing_foot_deviation_m: 5.177519895733749e-05
    forward_sim_deviation_m: 5.177519895733749e-05
    integrator_steps: 102
  forward_sim_deviation_m: 5.177519895733749e-05
  periodicity_residual: 4.397403774447639e-08
  dynamics_residual_N: 0.4371968234641628
  pair:
    periodicity_a_to_b: 4.397403774447639e-08
    periodicity_b_to_a: 1.9788869654036034e-08
    average_sagittal_velocity_mps: 0.499999999999985
    average_lateral_velocity_mps: -0.30000000000000226
    average_sagittal_velocity_error_mps: 1.4988010832439613e-14
    average_lateral_velocity_error_mps: 2.275957200481571e-15
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_p0_30_h_m0_05
step_cost:
  total: 4297.788443999546
  torque: 4137.872724053175
  posture: 159.91571994637079
problem_key: a82b44a63097bf8f
