problem:
  speed_mps: 0.2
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
iterations: 37
solve_time_s: 5.201666337000006
dynamics_time_s: 1.0692014049959653
cost:
  total: 3523.2853103519415
  torque: 3449.1929471309804
  posture: 74.09236322096089
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.3507514644910454e-06
    stance_foot_height_m: 2.6548609446189197e-06
    rod_closure_m: 2.011133481971683e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.877162589321801e-05
    average_torso_yaw_rad: 3.295325771569932e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.023118274477249e-12
    touchdown_foot_height_m: 2.7166255356370073e-12
    impact_velocity_xy_mps: 3.4456942854532713e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.635980405647388e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.5122347818419257e-11
  worst_violation: 6.877162589321801e-05
  forward_simulation:
    pelvis_deviation_m: 0.00013897898182820164
    swing_foot_deviation_m: 0.0020769276716041144
    forward_sim_deviation_m: 0.0020769276716041144
    integrator_steps: 201
  forward_sim_deviation_m: 0.0020769276716041144
  periodicity_residual: 5.32155208787799e-10
  dynamics_residual_N: 1.1822971598995764
initial_guess: warm-primal-dual
problem_key: 9887070ac0834998
