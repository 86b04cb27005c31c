problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.3
  step_height_m: 0.05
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
iterations: 22
solve_time_s: 5.903534461998788
dynamics_time_s: 1.4294445780251408
cost:
  total: 4519.906773502064
  torque: 4339.951360073135
  posture: 179.95541342892892
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3825534523476124e-07
    stance_foot_height_m: 1.3825534418004937e-07
    rod_closure_m: 1.473587918354724e-10
    friction_cone_N: 7.466177827706291e-10
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.200986473429026e-07
    average_torso_yaw_rad: 4.723372573687927e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0702004646167343e-14
    touchdown_foot_height_m: 5.766220834146907e-15
    impact_velocity_xy_mps: 1.0671745930522503e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.865174681370263e-14
  worst_violation: 4.723372573687927e-07
  forward_simulation:
    pelvis_deviation_m: 1.4195060332618834e-06
    swing_foot_deviation_m: 1.6885574153731196e-05
    forward_sim_deviation_m: 1.6885574153731196e-05
    integrator_steps: 103
  forward_sim_deviation_m: 1.6885574153731196e-05
  periodicity_residual: 3.728684916382008e-09
  dynamics_residual_N: 0.30263292616304405
  pair:
    periodicity_a_to_b: 3.728684916382008e-09
    periodicity_b_to_a: 3.693169325913459e-09
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: 0.30000000000000004
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_30_h_p0_05
step_cost:
  total: 4558.454250242998
  torque: 4382.474665461503
  posture: 175.97958478149502
problem_key: 376b32292b8298a2
