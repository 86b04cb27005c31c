problem:
  speed_mps: 0.6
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
iterations: 34
solve_time_s: 9.935236707999138
dynamics_time_s: 3.4004556289910397
cost:
  total: 3849.7382687146987
  torque: 3723.7178332999733
  posture: 126.02043541472524
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.807795288223668e-06
    stance_foot_height_m: 8.089110970291302e-07
    rod_closure_m: 1.249341741171861e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.562945788907747e-06
    average_torso_yaw_rad: 5.16644777394772e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5673073868990904e-10
    touchdown_foot_height_m: 2.1353627199793834e-11
    impact_velocity_xy_mps: 8.022513486860561e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 6.8833827526759706e-15
    unit_quaternion: 2.0938561995365035e-10
  worst_violation: 9.562945788907747e-06
  forward_simulation:
    pelvis_deviation_m: 7.565707544880136e-06
    swing_foot_deviation_m: 3.882590049429689e-05
    forward_sim_deviation_m: 3.882590049429689e-05
    integrator_steps: 220
  forward_sim_deviation_m: 3.882590049429689e-05
  periodicity_residual: 1.7428497312010904e-08
  dynamics_residual_N: 0.44070378611163896
initial_guess: warm-primal-dual
problem_key: 85382aa14b5feec8
