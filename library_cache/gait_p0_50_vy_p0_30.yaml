problem:
  speed_mps: 0.5
  lateral_speed_mps: 0.3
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
iterations: 28
solve_time_s: 5.985370009999315
dynamics_time_s: 1.3893758289996185
cost:
  total: 3890.8022435940784
  torque: 3737.9747034079965
  posture: 152.8275401860817
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5678656954676295e-07
    stance_foot_height_m: 1.4938408490761113e-07
    rod_closure_m: 9.212119955748221e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.023179205197574e-07
    average_torso_yaw_rad: 2.2661868980000145e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.258086731755105e-14
    touchdown_foot_height_m: 2.125383202766784e-14
    impact_velocity_xy_mps: 1.0628629920628185e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.3322676295501878e-15
  worst_violation: 2.2661868980000145e-07
  forward_simulation:
    pelvis_deviation_m: 9.690932889157019e-07
    swing_foot_deviation_m: 1.9149793648046905e-05
    forward_sim_deviation_m: 1.9149793648046905e-05
    integrator_steps: 103
  forward_sim_deviation_m: 1.9149793648046905e-05
  periodicity_residual: 4.31436508741001e-09
  dynamics_residual_N: 0.2269990261899082
  pair:
    periodicity_a_to_b: 4.2289245438809075e-09
    periodicity_b_to_a: 4.31436508741001e-09
    average_sagittal_velocity_mps: 0.5
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_m0_30
step_cost:
  total: 3926.666139698661
  torque: 3778.7994635340983
  posture: 147.8666761645625
problem_key: a998ed8c1623e052
