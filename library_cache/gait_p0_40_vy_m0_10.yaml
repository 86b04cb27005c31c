problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.1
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
iterations: 18
solve_time_s: 5.992868373999954
dynamics_time_s: 1.399235443015641
cost:
  total: 3758.753698833621
  torque: 3654.469394759163
  posture: 104.28430407445794
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.519030095770596e-08
    stance_foot_height_m: 5.0223864261900175e-08
    rod_closure_m: 3.0962787889166066e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.129697256084438e-07
    average_torso_yaw_rad: 2.988478420463828e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.986037442143769e-13
    touchdown_foot_height_m: 4.168124179138033e-13
    impact_velocity_xy_mps: 8.250806288190304e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.552713678800501e-15
  worst_violation: 2.988478420463828e-07
  forward_simulation:
    pelvis_deviation_m: 1.6776482766010363e-07
    swing_foot_deviation_m: 2.6196384302182894e-06
    forward_sim_deviation_m: 2.6196384302182894e-06
    integrator_steps: 109
  forward_sim_deviation_m: 2.6196384302182894e-06
  periodicity_residual: 4.282913801390009e-09
  dynamics_residual_N: 0.05298602834684374
  pair:
    periodicity_a_to_b: 4.282913801390009e-09
    periodicity_b_to_a: 4.251330176785473e-09
    average_sagittal_velocity_mps: 0.40000000000000013
    average_lateral_velocity_mps: -0.10000000000000002
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_p0_10
step_cost:
  total: 3761.96237284089
  torque: 3655.15616364262
  posture: 106.80620919827035
problem_key: a516ba23a0a876da
