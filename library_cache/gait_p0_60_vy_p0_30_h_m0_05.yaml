problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.3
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
iterations: 11
solve_time_s: 7.6980078339984175
dynamics_time_s: 2.0647846610081615
cost:
  total: 4260.636591066471
  torque: 4094.1085258392086
  posture: 166.52806522726206
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.0223725030892323e-06
    stance_foot_height_m: 8.110046731540921e-07
    rod_closure_m: 1.1972289826189808e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.280562436697428e-06
    average_torso_yaw_rad: 3.735275756300109e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.052178129654973e-12
    touchdown_foot_height_m: 6.670775043460253e-13
    impact_velocity_xy_mps: 4.5102286272066805e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.286882043264995e-13
  worst_violation: 9.280562436697428e-06
  forward_simulation:
    pelvis_deviation_m: 4.696282471901697e-06
    swing_foot_deviation_m: 4.3257400738739585e-05
    forward_sim_deviation_m: 4.3257400738739585e-05
    integrator_steps: 99
  forward_sim_deviation_m: 4.3257400738739585e-05
  periodicity_residual: 3.912465906807938e-08
  dynamics_residual_N: 0.40974072336060985
  pair:
    periodicity_a_to_b: 2.1287277718329278e-08
    periodicity_b_to_a: 3.912465906807938e-08
    average_sagittal_velocity_mps: 0.5999999999999992
    average_lateral_velocity_mps: 0.30000000000000193
    average_sagittal_velocity_error_mps: 7.771561172376096e-16
    average_lateral_velocity_error_mps: 1.942890293094024e-15
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_30_h_m0_05
step_cost:
  total: 4176.196612926766
  torque: 4017.245814855328
  posture: 158.95079807143765
problem_key: 7e0e7e995ef30b72
