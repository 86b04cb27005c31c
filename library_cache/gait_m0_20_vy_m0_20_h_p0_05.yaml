problem:
  speed_mps: -0.2
  lateral_speed_mps: -0.2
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
iterations: 11
solve_time_s: 4.641123699999298
dynamics_time_s: 1.1262380180778564
cost:
  total: 4250.325146197466
  torque: 4169.44516996538
  posture: 80.87997623208605
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.832185197094056e-08
    stance_foot_height_m: 6.95579266338231e-08
    rod_closure_m: 5.7013727072785514e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.39785859323207e-08
    average_torso_yaw_rad: 2.923256984604399e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.473594471337918e-10
    touchdown_foot_height_m: 5.7815696674623496e-11
    impact_velocity_xy_mps: 1.6387960433128512e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.2367884494324244e-13
  worst_violation: 2.923256984604399e-07
  forward_simulation:
    pelvis_deviation_m: 6.702162454159565e-08
    swing_foot_deviation_m: 2.017181458927563e-06
    forward_sim_deviation_m: 2.017181458927563e-06
    integrator_steps: 115
  forward_sim_deviation_m: 2.017181458927563e-06
  periodicity_residual: 4.045948354125528e-09
  dynamics_residual_N: 0.03617930123474977
  pair:
    periodicity_a_to_b: 4.045948354125528e-09
    periodicity_b_to_a: 3.9760019721057915e-09
    average_sagittal_velocity_mps: -0.2000000000000001
    average_lateral_velocity_mps: -0.2000000000000001
    average_sagittal_velocity_error_mps: 8.326672684688674e-17
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_m0_20_vy_p0_20_h_p0_05
step_cost:
  total: 4162.92650426242
  torque: 4082.8450534503904
  posture: 80.08145081202976
problem_key: 674b8c10b1d8b7ac
