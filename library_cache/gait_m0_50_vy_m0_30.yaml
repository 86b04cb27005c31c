problem:
  speed_mps: -0.5
  lateral_speed_mps: -0.3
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
iterations: 19
solve_time_s: 4.374408407005831
dynamics_time_s: 1.0037020110103185
cost:
  total: 3813.3912001865474
  torque: 3660.730576987098
  posture: 152.66062319944902
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5202315098439279e-07
    stance_foot_height_m: 1.0901549981484626e-07
    rod_closure_m: 8.501666037830091e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.9874526386365393e-07
    average_torso_yaw_rad: 2.3219533609427148e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4249977784997095e-12
    touchdown_foot_height_m: 8.935491235817494e-13
    impact_velocity_xy_mps: 8.366319789732124e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-16
  worst_violation: 2.3219533609427148e-07
  forward_simulation:
    pelvis_deviation_m: 1.281676041019439e-07
    swing_foot_deviation_m: 5.5637975805320046e-06
    forward_sim_deviation_m: 5.5637975805320046e-06
    integrator_steps: 105
  forward_sim_deviation_m: 5.5637975805320046e-06
  periodicity_residual: 4.322944335832801e-09
  dynamics_residual_N: 0.22584203585852158
  pair:
    periodicity_a_to_b: 4.322944335832801e-09
    periodicity_b_to_a: 3.975229645458711e-09
    average_sagittal_velocity_mps: -0.5
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_p0_30
step_cost:
  total: 3770.2259355775936
  torque: 3622.909731748609
  posture: 147.3162038289847
problem_key: ca22f610368efd86
