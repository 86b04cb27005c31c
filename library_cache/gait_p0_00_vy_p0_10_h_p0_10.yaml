problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.1
  step_height_m: 0.1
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
iterations: 88
solve_time_s: 48.72387794699898
dynamics_time_s: 17.832070860917156
cost:
  total: 4615.775364658188
  torque: 4542.096860729358
  posture: 73.67850392882929
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.8610125276523624e-06
    stance_foot_height_m: 1.3571407236276367e-06
    rod_closure_m: 2.889025685348656e-10
    friction_cone_N: 1.1598690967196593e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2533905394294466e-05
    average_torso_yaw_rad: 3.518311886908975e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2231157994048704e-10
    touchdown_foot_height_m: 1.1170925295900247e-11
    impact_velocity_xy_mps: 2.88505744088733e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1390888232654106e-13
  worst_violation: 1.2533905394294466e-05
  forward_simulation:
    pelvis_deviation_m: 1.8682571485862022e-05
    swing_foot_deviation_m: 0.0001449509225239584
    forward_sim_deviation_m: 0.0001449509225239584
    integrator_steps: 102
  forward_sim_deviation_m: 0.0001449509225239584
  periodicity_residual: 2.178986369116842e-08
  dynamics_residual_N: 0.23340746625356257
  pair:
    periodicity_a_to_b: 2.178986369116842e-08
    periodicity_b_to_a: 1.8486024044861438e-08
    average_sagittal_velocity_mps: 5.204170427930421e-17
    average_lateral_velocity_mps: 0.10000000000000009
    average_sagittal_velocity_error_mps: 5.204170427930421e-17
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_m0_10_h_p0_10
step_cost:
  total: 4653.702605693265
  torque: 4579.7386783570555
  posture: 73.96392733620948
problem_key: 241e1d6f7d5e7646
