problem:
  speed_mps: -0.5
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
iterations: 30
solve_time_s: 3.9764831769998636
dynamics_time_s: 0.7650259560009545
cost:
  total: 3572.279877542836
  torque: 3457.648113917256
  posture: 114.63176362557991
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.2245351170319116e-05
    stance_foot_height_m: 6.800714842290778e-06
    rod_closure_m: 4.1407366424550673e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.098962986998852e-05
    average_torso_yaw_rad: 9.619683895159895e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.3123734348162e-14
    touchdown_foot_height_m: 9.810485757100196e-13
    impact_velocity_xy_mps: 1.8067797258325413e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.9984014443252818e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.4510614931850796e-12
  worst_violation: 7.098962986998852e-05
  forward_simulation:
    pelvis_deviation_m: 0.00022728853601143418
    swing_foot_deviation_m: 0.0024048923571328047
    forward_sim_deviation_m: 0.0024048923571328047
    integrator_steps: 218
  forward_sim_deviation_m: 0.0024048923571328047
  periodicity_residual: 1.458815845900574e-10
  dynamics_residual_N: 4.165086394541639
initial_guess: warm-primal-dual
problem_key: 2c47adcd30bf7c87
