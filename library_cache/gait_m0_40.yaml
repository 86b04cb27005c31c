problem:
  speed_mps: -0.4
  step_time_s: 0.4
  num_knots: 16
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
  stance_width_m: 0.27
  solver:
    name: ipopt
    hessian: exact
    exact_mu_init: 0.0001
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
iterations: 30
solve_time_s: 9.546535395999854
dynamics_time_s: 5.588870098002644
cost:
  total: 3550.631999890978
  torque: 3440.4915054880066
  posture: 110.14049440297147
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.994187907071454e-05
    stance_foot_height_m: 5.7894203054562055e-06
    rod_closure_m: 3.7244751727172343e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.191057938533293e-05
    average_torso_yaw_rad: 9.116928050673621e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4425824850186904e-13
    touchdown_foot_height_m: 8.795464356836646e-13
    impact_velocity_xy_mps: 3.957723038183758e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.27675647831893e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 9.001688283660769e-13
  worst_violation: 8.191057938533293e-05
  forward_simulation:
    pelvis_deviation_m: 0.00030176837227138364
    swing_foot_deviation_m: 0.0030211143866859607
    forward_sim_deviation_m: 0.0030211143866859607
    integrator_steps: 186
  forward_sim_deviation_m: 0.0030211143866859607
  periodicity_residual: 1.5342127568374053e-10
  dynamics_residual_N: 4.181552208961051
initial_guess: warm-primal-dual
problem_key: ecd4d460567b97b7
