problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.0
  step_height_m: 0.1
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
iterations: 11
solve_time_s: 1.4366332790013985
dynamics_time_s: 0.40790999698947417
cost:
  total: 4540.638380312803
  torque: 4454.008178146002
  posture: 86.63020216680034
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.778599087932992e-08
    stance_foot_height_m: 8.478593956778857e-08
    rod_closure_m: 1.1104595021294017e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.890408240638672e-08
    average_torso_yaw_rad: 3.3081483580277293e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.617643586920341e-11
    touchdown_foot_height_m: 3.549632809907166e-12
    impact_velocity_xy_mps: 1.8071741314778372e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    unit_quaternion: 4.440892098500626e-16
  worst_violation: 3.3081483580277293e-07
  forward_simulation:
    pelvis_deviation_m: 1.2419753874521554e-07
    swing_foot_deviation_m: 2.949343485336449e-06
    forward_sim_deviation_m: 2.949343485336449e-06
    integrator_steps: 114
  forward_sim_deviation_m: 2.949343485336449e-06
  periodicity_residual: 3.839445872344527e-09
  dynamics_residual_N: 0.07015297304235446
initial_guess: warm-primal-dual
problem_key: f34ac25bed0daf5e
