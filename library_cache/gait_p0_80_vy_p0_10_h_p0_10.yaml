problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.1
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
iterations: 13
solve_time_s: 3.1547422150033526
dynamics_time_s: 0.7631538600107888
cost:
  total: 4863.150920044023
  torque: 4713.260952060481
  posture: 149.88996798354174
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2742506840662804e-07
    stance_foot_height_m: 1.2742473410459754e-07
    rod_closure_m: 1.5988044221870723e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.9982649431554245e-07
    average_torso_yaw_rad: 5.187469475633963e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.399622400453831e-12
    touchdown_foot_height_m: 9.229561559465083e-13
    impact_velocity_xy_mps: 1.7308220828793353e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5543122344752192e-15
  worst_violation: 5.187469475633963e-07
  forward_simulation:
    pelvis_deviation_m: 4.0289248923495345e-07
    swing_foot_deviation_m: 8.623417438247462e-06
    forward_sim_deviation_m: 8.623417438247462e-06
    integrator_steps: 103
  forward_sim_deviation_m: 8.623417438247462e-06
  periodicity_residual: 3.762421041386688e-09
  dynamics_residual_N: 0.13646167221623884
  pair:
    periodicity_a_to_b: 3.762421041386688e-09
    periodicity_b_to_a: 3.5396654496366864e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: 0.10000000000000009
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_m0_10_h_p0_10
step_cost:
  total: 4872.372450805604
  torque: 4724.398566447369
  posture: 147.9738843582341
problem_key: 1b6cdd43df1ad8d6
