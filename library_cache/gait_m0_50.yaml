problem:
  speed_mps: -0.5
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
iterations: 36
solve_time_s: 10.031480525001825
dynamics_time_s: 3.437677748999704
cost:
  total: 3714.9715708622025
  torque: 3588.6358605029145
  posture: 126.33571035928789
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3027217227873367e-06
    stance_foot_height_m: 4.917498066317472e-07
    rod_closure_m: 1.472580946071389e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0001393745870387e-05
    average_torso_yaw_rad: 4.6999326247477644e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.124831522791835e-11
    touchdown_foot_height_m: 1.3730301617886909e-11
    impact_velocity_xy_mps: 2.2905847357757025e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.55351295663786e-15
    unit_quaternion: 8.667955242458447e-12
  worst_violation: 1.0001393745870387e-05
  forward_simulation:
    pelvis_deviation_m: 9.992167841007855e-06
    swing_foot_deviation_m: 0.00011125241425205036
    forward_sim_deviation_m: 0.00011125241425205036
    integrator_steps: 232
  forward_sim_deviation_m: 0.00011125241425205036
  periodicity_residual: 2.0147799262293375e-08
  dynamics_residual_N: 0.2636200346051769
initial_guess: warm-primal-dual
problem_key: 5f3e3bae7c1e5f04
