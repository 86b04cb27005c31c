problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.3
  step_height_m: -0.05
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
iterations: 12
solve_time_s: 10.177955635997932
dynamics_time_s: 3.070800928013341
cost:
  total: 4552.893295642438
  torque: 4375.654570676523
  posture: 177.23872496591554
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.0172751906976103e-06
    stance_foot_height_m: 1.3514056405802832e-06
    rod_closure_m: 1.8041601546059383e-10
    friction_cone_N: 9.350140667221363e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.89801282449983e-06
    average_torso_yaw_rad: 5.432410880260464e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.379901271446005e-11
    touchdown_foot_height_m: 9.388149979638882e-12
    impact_velocity_xy_mps: 5.9294392312780886e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.6431300764452317e-13
  worst_violation: 9.89801282449983e-06
  forward_simulation:
    pelvis_deviation_m: 9.039953836605919e-06
    swing_foot_deviation_m: 8.315505687739578e-05
    forward_sim_deviation_m: 8.315505687739578e-05
    integrator_steps: 102
  forward_sim_deviation_m: 8.315505687739578e-05
  periodicity_residual: 3.232295675559271e-08
  dynamics_residual_N: 0.5990625209506675
  pair:
    periodicity_a_to_b: 3.232295675559271e-08
    periodicity_b_to_a: 2.2250654652111734e-08
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_30_h_m0_05
step_cost:
  total: 4643.074733709396
  torque: 4457.824749909397
  posture: 185.24998379999914
problem_key: 7d2122e2ff627e77
