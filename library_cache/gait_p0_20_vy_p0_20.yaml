problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.2
  step_height_m: 0.0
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
solve_time_s: 3.4436176309973234
dynamics_time_s: 0.7864433119975729
cost:
  total: 3851.5206837725227
  torque: 3778.7175369435763
  posture: 72.8031468289465
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.761782824800001e-08
    stance_foot_height_m: 4.2236481909152523e-08
    rod_closure_m: 2.3957724692991178e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.202511832550911e-08
    average_torso_yaw_rad: 2.8109174188468457e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.451874795190057e-14
    touchdown_foot_height_m: 2.3294560724806956e-13
    impact_velocity_xy_mps: 1.1568047626579758e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5054624213917123e-13
  worst_violation: 2.8109174188468457e-07
  forward_simulation:
    pelvis_deviation_m: 9.264864069821899e-08
    swing_foot_deviation_m: 1.7183614753823425e-06
    forward_sim_deviation_m: 1.7183614753823425e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.7183614753823425e-06
  periodicity_residual: 4.266320186019357e-09
  dynamics_residual_N: 0.02004940151565293
  pair:
    periodicity_a_to_b: 4.150565668936679e-09
    periodicity_b_to_a: 4.266320186019357e-09
    average_sagittal_velocity_mps: 0.20000000000000004
    average_lateral_velocity_mps: 0.19999999999999984
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_m0_20
step_cost:
  total: 3856.293851449119
  torque: 3783.5024858441743
  posture: 72.79136560494435
problem_key: a0dfbb21e3f53351
