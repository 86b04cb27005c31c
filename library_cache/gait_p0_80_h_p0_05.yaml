problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.0
  step_height_m: 0.05
  step_time_s: 0.4
  num_knots: 11
  refined_end_intervals: 2
  collocation: lobatto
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
    cold_start: auto
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    banded_stage_mu_init: 1.0e-07
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 15
solve_time_s: 2.9943037620032555
dynamics_time_s: 0.9326249049772741
cost:
  total: 4426.404857587907
  torque: 4287.594238220179
  posture: 138.81061936772727
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.4053951156306477e-07
    stance_foot_height_m: 1.4053932806401548e-07
    rod_closure_m: 8.162892584095971e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.6764645087116845e-07
    average_torso_yaw_rad: 5.32935161231575e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.725152097595429e-12
    touchdown_foot_height_m: 5.100642130884125e-13
    impact_velocity_xy_mps: 1.1039240702115372e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    unit_quaternion: 6.661338147750939e-16
  worst_violation: 5.32935161231575e-07
  forward_simulation:
    pelvis_deviation_m: 4.745065979233752e-07
    swing_foot_deviation_m: 7.165377988361847e-06
    forward_sim_deviation_m: 7.165377988361847e-06
    integrator_steps: 102
  forward_sim_deviation_m: 7.165377988361847e-06
  periodicity_residual: 3.955292093849039e-09
  dynamics_residual_N: 0.10433378972537
initial_guess: warm-primal-dual
problem_key: f546da84486ab240
