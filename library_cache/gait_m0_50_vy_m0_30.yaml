problem:
  speed_mps: -0.5
  lateral_speed_mps: -0.3
  step_height_m: 0.0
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
iterations: 15
solve_time_s: 3.9444936780055286
dynamics_time_s: 1.0753911740030162
cost:
  total: 3824.0650029683475
  torque: 3676.914562152597
  posture: 147.15044081575053
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.0933206227046206e-06
    stance_foot_height_m: 9.428992519822099e-07
    rod_closure_m: 1.61139879217842e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.296013011761385e-05
    average_torso_yaw_rad: 1.9521284232984146e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.0065661945505432e-12
    touchdown_foot_height_m: 9.117082089282746e-13
    impact_velocity_xy_mps: 7.414763247837186e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.6645352591003757e-14
  worst_violation: 1.296013011761385e-05
  forward_simulation:
    pelvis_deviation_m: 1.8474687066103016e-05
    swing_foot_deviation_m: 0.0001950955364039436
    forward_sim_deviation_m: 0.0001950955364039436
    integrator_steps: 99
  forward_sim_deviation_m: 0.0001950955364039436
  periodicity_residual: 1.307440258835335e-07
  dynamics_residual_N: 0.40592710722727965
  pair:
    periodicity_a_to_b: 8.108705928933091e-08
    periodicity_b_to_a: 1.307440258835335e-07
    average_sagittal_velocity_mps: -0.5
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_p0_30
step_cost:
  total: 3781.2201465521375
  torque: 3639.0440351715
  posture: 142.17611138063762
problem_key: 1947b05ca705d9ae
