problem:
  speed_mps: -0.6
  lateral_speed_mps: -0.3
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
solve_time_s: 6.118009183999675
dynamics_time_s: 1.5693100220305496
cost:
  total: 4722.8403470209605
  torque: 4556.277443881744
  posture: 166.56290313921642
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.8527474109075737e-07
    stance_foot_height_m: 1.3184323406634224e-07
    rod_closure_m: 1.482911571315526e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.8821364452057266e-07
    average_torso_yaw_rad: 4.199848956771505e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.2928308942941587e-11
    touchdown_foot_height_m: 2.7343266539858746e-12
    impact_velocity_xy_mps: 8.332336556837738e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0524914273446484e-13
  worst_violation: 4.199848956771505e-07
  forward_simulation:
    pelvis_deviation_m: 3.369910612964627e-07
    swing_foot_deviation_m: 1.3868678204283093e-05
    forward_sim_deviation_m: 1.3868678204283093e-05
    integrator_steps: 105
  forward_sim_deviation_m: 1.3868678204283093e-05
  periodicity_residual: 3.834709660921476e-09
  dynamics_residual_N: 0.23073699177078666
  pair:
    periodicity_a_to_b: 3.834709660921476e-09
    periodicity_b_to_a: 3.6907925604623415e-09
    average_sagittal_velocity_mps: -0.5999999999999992
    average_lateral_velocity_mps: -0.30000000000000027
    average_sagittal_velocity_error_mps: 7.771561172376096e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_p0_30_h_p0_10
step_cost:
  total: 4640.217267772818
  torque: 4481.675348788264
  posture: 158.5419189845535
problem_key: a1b939401001f5a5
