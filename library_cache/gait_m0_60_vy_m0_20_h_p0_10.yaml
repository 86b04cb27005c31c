problem:
  speed_mps: -0.6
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
solve_time_s: 6.0778871630027425
dynamics_time_s: 1.577753354977176
cost:
  total: 4668.9520866777
  torque: 4522.65911066234
  posture: 146.29297601535998
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.8752349791040235e-07
    stance_foot_height_m: 1.41434159800502e-07
    rod_closure_m: 1.4213197285783963e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.2019243430094268e-07
    average_torso_yaw_rad: 4.568066459267276e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5499208067114773e-12
    touchdown_foot_height_m: 8.008455010255489e-13
    impact_velocity_xy_mps: 6.84694835551003e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5987211554602254e-14
  worst_violation: 4.568066459267276e-07
  forward_simulation:
    pelvis_deviation_m: 2.5726440133804105e-07
    swing_foot_deviation_m: 8.06228685449928e-06
    forward_sim_deviation_m: 8.06228685449928e-06
    integrator_steps: 106
  forward_sim_deviation_m: 8.06228685449928e-06
  periodicity_residual: 3.768346967802927e-09
  dynamics_residual_N: 0.20396369765713906
  pair:
    periodicity_a_to_b: 3.768346967802927e-09
    periodicity_b_to_a: 3.6556101479234826e-09
    average_sagittal_velocity_mps: -0.5999999999999998
    average_lateral_velocity_mps: -0.2000000000000001
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_20_h_p0_10
step_cost:
  total: 4609.454381038291
  torque: 4468.923474721208
  posture: 140.53090631708343
problem_key: c77e08732e3a4d50
