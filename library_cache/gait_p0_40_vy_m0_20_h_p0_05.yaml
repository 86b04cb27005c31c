problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.2
  step_height_m: 0.05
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
iterations: 10
solve_time_s: 8.209274405002361
dynamics_time_s: 2.2378779059799854
cost:
  total: 4267.16502469737
  torque: 4168.065984423607
  posture: 99.09904027376334
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.7745122665328035e-06
    stance_foot_height_m: 1.0625272809094977e-06
    rod_closure_m: 1.8235479792849674e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0903824239872783e-05
    average_torso_yaw_rad: 3.708012136607094e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.3027898145420196e-11
    touchdown_foot_height_m: 3.6027292260598642e-12
    impact_velocity_xy_mps: 8.130067452594147e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.1508129438861943e-13
  worst_violation: 1.0903824239872783e-05
  forward_simulation:
    pelvis_deviation_m: 1.3525371739401567e-05
    swing_foot_deviation_m: 7.831535323017226e-05
    forward_sim_deviation_m: 7.831535323017226e-05
    integrator_steps: 100
  forward_sim_deviation_m: 7.831535323017226e-05
  periodicity_residual: 2.182517455651123e-08
  dynamics_residual_N: 0.506227766036492
  pair:
    periodicity_a_to_b: 2.182517455651123e-08
    periodicity_b_to_a: 1.7344752079040404e-08
    average_sagittal_velocity_mps: 0.4000000000000048
    average_lateral_velocity_mps: -0.1999999999999987
    average_sagittal_velocity_error_mps: 4.773959005888173e-15
    average_lateral_velocity_error_mps: 1.304512053934559e-15
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_20_h_p0_05
step_cost:
  total: 4215.15390949778
  torque: 4115.037669969029
  posture: 100.11623952875104
problem_key: a8ad6ef10bdc45b7
