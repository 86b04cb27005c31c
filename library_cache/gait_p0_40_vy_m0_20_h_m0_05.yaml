problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.2
  step_height_m: -0.05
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
solve_time_s: 3.7787359499998274
dynamics_time_s: 0.9111545210180338
cost:
  total: 4131.539632738907
  torque: 4030.4129302125566
  posture: 101.12670252635002
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.872058968907194e-08
    stance_foot_height_m: 7.282882968223658e-08
    rod_closure_m: 4.813882625853694e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.003785888318018e-08
    average_torso_yaw_rad: 2.166223116127088e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.316050840312678e-12
    touchdown_foot_height_m: 5.616895837334823e-13
    impact_velocity_xy_mps: 7.697140667894953e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1102230246251565e-14
  worst_violation: 2.166223116127088e-07
  forward_simulation:
    pelvis_deviation_m: 1.4115587344769017e-07
    swing_foot_deviation_m: 1.3483724337288078e-06
    forward_sim_deviation_m: 1.3483724337288078e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.3483724337288078e-06
  periodicity_residual: 4.237316497679444e-09
  dynamics_residual_N: 0.06843720908947759
  pair:
    periodicity_a_to_b: 4.237316497679444e-09
    periodicity_b_to_a: 4.173366208171103e-09
    average_sagittal_velocity_mps: 0.40000000000000013
    average_lateral_velocity_mps: -0.2000000000000001
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_20_h_m0_05
step_cost:
  total: 4205.792161699353
  torque: 4101.612974442259
  posture: 104.17918725709352
problem_key: 21e92cf734777f35
