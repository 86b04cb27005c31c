problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.2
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
iterations: 15
solve_time_s: 8.592907564001507
dynamics_time_s: 2.133810148035991
cost:
  total: 4624.301860258313
  torque: 4520.820859109241
  posture: 103.4810011490734
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1752433363987347e-07
    stance_foot_height_m: 1.0871925250344194e-07
    rod_closure_m: 1.24373178422843e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.93540401591376e-07
    average_torso_yaw_rad: 3.331990434214324e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.062501739841487e-11
    touchdown_foot_height_m: 4.6015968813151176e-12
    impact_velocity_xy_mps: 9.141496587483644e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.14823772291129e-14
  worst_violation: 3.331990434214324e-07
  forward_simulation:
    pelvis_deviation_m: 1.912420664979068e-07
    swing_foot_deviation_m: 3.4041654528939886e-06
    forward_sim_deviation_m: 3.4041654528939886e-06
    integrator_steps: 108
  forward_sim_deviation_m: 3.4041654528939886e-06
  periodicity_residual: 3.730147524194649e-09
  dynamics_residual_N: 0.0782666893824171
  pair:
    periodicity_a_to_b: 3.730147524194649e-09
    periodicity_b_to_a: 3.6891398824678845e-09
    average_sagittal_velocity_mps: -0.4000000000000004
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 3.885780586188048e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_20_h_p0_10
step_cost:
  total: 4551.5507364993755
  torque: 4451.830388214938
  posture: 99.72034828443834
problem_key: ab78e24a99423945
