problem:
  speed_mps: 0.7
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
iterations: 36
solve_time_s: 5.779718722000325
dynamics_time_s: 1.255163405995063
cost:
  total: 3705.7451056536524
  torque: 3582.1126107488785
  posture: 123.63249490477395
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1841793393890798e-05
    stance_foot_height_m: 7.731958997891919e-06
    rod_closure_m: 3.4484881616947405e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.444718135651122e-05
    average_torso_yaw_rad: 4.855036586323171e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.516183632213522e-12
    touchdown_foot_height_m: 1.0385386994826717e-11
    impact_velocity_xy_mps: 7.429571454581341e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 8.770761894538737e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 4.102873596423251e-11
  worst_violation: 6.444718135651122e-05
  forward_simulation:
    pelvis_deviation_m: 6.781384243509606e-05
    swing_foot_deviation_m: 0.0017359773365248578
    forward_sim_deviation_m: 0.0017359773365248578
    integrator_steps: 205
  forward_sim_deviation_m: 0.0017359773365248578
  periodicity_residual: 1.488321355047617e-09
  dynamics_residual_N: 1.9307292506695077
initial_guess: warm-primal-dual
problem_key: e97b7c31d628dc29
