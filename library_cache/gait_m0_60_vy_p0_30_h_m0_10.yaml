problem:
  speed_mps: -0.6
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
iterations: 16
solve_time_s: 3.942103578003298
dynamics_time_s: 0.9700215429911623
cost:
  total: 4393.686034183588
  torque: 4218.122336373961
  posture: 175.5636978096266
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2993780945658173e-07
    stance_foot_height_m: 1.2993881683132091e-07
    rod_closure_m: 7.761513654003238e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1749687472371865e-07
    average_torso_yaw_rad: 3.504443082605205e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.076263607769433e-11
    touchdown_foot_height_m: 9.456185834366693e-13
    impact_velocity_xy_mps: 1.2044700306579337e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5543122344752192e-15
  worst_violation: 3.504443082605205e-07
  forward_simulation:
    pelvis_deviation_m: 1.0115386002591165e-07
    swing_foot_deviation_m: 1.3643939086030764e-06
    forward_sim_deviation_m: 1.3643939086030764e-06
    integrator_steps: 105
  forward_sim_deviation_m: 1.3643939086030764e-06
  periodicity_residual: 4.164365130510106e-09
  dynamics_residual_N: 0.06466555461011225
  pair:
    periodicity_a_to_b: 3.7872814884210015e-09
    periodicity_b_to_a: 4.164365130510106e-09
    average_sagittal_velocity_mps: -0.6000000000000001
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_30_h_m0_10
step_cost:
  total: 4342.103672474595
  torque: 4165.744236457607
  posture: 176.3594360169881
problem_key: 7be78c9246c3e17e
