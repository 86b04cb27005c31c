problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.1
  step_height_m: -0.1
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
iterations: 18
solve_time_s: 5.4952157709994935
dynamics_time_s: 1.2623655869974755
cost:
  total: 4369.180027566899
  torque: 4251.969571905623
  posture: 117.21045566127628
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1151222868710509e-07
    stance_foot_height_m: 1.0457176934791645e-07
    rod_closure_m: 7.765776910417799e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.62083819191115e-07
    average_torso_yaw_rad: 2.4476633393017127e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.814168817342866e-14
    touchdown_foot_height_m: 1.940114735532461e-13
    impact_velocity_xy_mps: 9.066448113104197e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.215650382226158e-15
  worst_violation: 2.4476633393017127e-07
  forward_simulation:
    pelvis_deviation_m: 1.9860355676735915e-07
    swing_foot_deviation_m: 8.124452438080819e-07
    forward_sim_deviation_m: 8.124452438080819e-07
    integrator_steps: 107
  forward_sim_deviation_m: 8.124452438080819e-07
  periodicity_residual: 4.249454788052276e-09
  dynamics_residual_N: 0.06843800978392522
  pair:
    periodicity_a_to_b: 4.215624960224318e-09
    periodicity_b_to_a: 4.249454788052276e-09
    average_sagittal_velocity_mps: 0.4000000000000002
    average_lateral_velocity_mps: 0.10000000000000005
    average_sagittal_velocity_error_mps: 1.6653345369377348e-16
    average_lateral_velocity_error_mps: 4.163336342344337e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_m0_10_h_m0_10
step_cost:
  total: 4331.974035215101
  torque: 4218.186510357996
  posture: 113.78752485710544
problem_key: 4f872ef57a053e37
