problem:
  speed_mps: -0.5
  lateral_speed_mps: 0.3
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
iterations: 29
solve_time_s: 7.0039500200000475
dynamics_time_s: 1.6883093289798126
cost:
  total: 4371.018306436854
  torque: 4206.834665689686
  posture: 164.18364074716894
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1546771221809804e-07
    stance_foot_height_m: 1.1546117122118726e-07
    rod_closure_m: 7.257505707514156e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.063406186764318e-07
    average_torso_yaw_rad: 2.3451545812713456e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.0882674463771947e-11
    touchdown_foot_height_m: 2.1846413567061518e-12
    impact_velocity_xy_mps: 1.5461044770848087e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.1530333899354446e-14
  worst_violation: 2.3451545812713456e-07
  forward_simulation:
    pelvis_deviation_m: 1.3028826127693644e-07
    swing_foot_deviation_m: 1.5029389075969666e-06
    forward_sim_deviation_m: 1.5029389075969666e-06
    integrator_steps: 107
  forward_sim_deviation_m: 1.5029389075969666e-06
  periodicity_residual: 4.441887468953354e-09
  dynamics_residual_N: 0.0516947376944934
  pair:
    periodicity_a_to_b: 4.041600165649584e-09
    periodicity_b_to_a: 4.441887468953354e-09
    average_sagittal_velocity_mps: -0.4999999999999938
    average_lateral_velocity_mps: 0.30000000000000093
    average_sagittal_velocity_error_mps: 6.217248937900877e-15
    average_lateral_velocity_error_mps: 9.43689570931383e-16
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_m0_30_h_m0_10
step_cost:
  total: 4308.526694907974
  torque: 4143.141911223328
  posture: 165.3847836846463
problem_key: 5e6fb29d2228a294
