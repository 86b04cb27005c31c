problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.0
  step_height_m: 0.0
  step_time_s: 0.4
  num_knots: 18
  refined_end_intervals: 2
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
  lift_off_pitch_rate: true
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
    warm_start_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 87
solve_time_s: 13.401756189996377
dynamics_time_s: 4.044213781042345
cost:
  total: 3694.28881171006
  torque: 3623.9644741380703
  posture: 70.32433757199006
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.997073217782641e-06
    stance_foot_height_m: 3.1192559214743287e-07
    rod_closure_m: 1.272950633790515e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.891657822294444e-06
    average_torso_yaw_rad: 2.544650139794859e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.071678233909863e-11
    touchdown_foot_height_m: 3.0980426557469798e-12
    impact_velocity_xy_mps: 3.953304697490445e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 6.938893903907228e-17
    unit_quaternion: 5.524469770534779e-13
  worst_violation: 8.891657822294444e-06
  forward_simulation:
    pelvis_deviation_m: 9.943884599806572e-06
    swing_foot_deviation_m: 5.8514023686257595e-05
    forward_sim_deviation_m: 5.8514023686257595e-05
    integrator_steps: 223
  forward_sim_deviation_m: 5.8514023686257595e-05
  periodicity_residual: 1.577803365737651e-08
  dynamics_residual_N: 0.16551440245837057
initial_guess: cold, touchdown-only first
problem_key: 5c60bf8dc389f3e1
