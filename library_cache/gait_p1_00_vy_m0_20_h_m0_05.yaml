problem:
  speed_mps: 1.0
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
iterations: 12
solve_time_s: 3.0831414429994766
dynamics_time_s: 0.7325302180106519
cost:
  total: 4496.836020355224
  torque: 4339.933633025052
  posture: 156.9023873301722
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6969555620416354e-07
    stance_foot_height_m: 1.367610598032587e-07
    rod_closure_m: 5.999689633995331e-11
    friction_cone_N: 2.1665473647509887e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3545179000025522e-07
    average_torso_yaw_rad: 4.7102389412684645e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.431982593245509e-12
    touchdown_foot_height_m: 5.31200083919714e-13
    impact_velocity_xy_mps: 9.02821827714062e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.4202861936828413e-14
  worst_violation: 4.7102389412684645e-07
  forward_simulation:
    pelvis_deviation_m: 4.507059193025733e-07
    swing_foot_deviation_m: 3.591610754141959e-06
    forward_sim_deviation_m: 3.591610754141959e-06
    integrator_steps: 102
  forward_sim_deviation_m: 3.591610754141959e-06
  periodicity_residual: 4.5102810375396984e-09
  dynamics_residual_N: 0.14617262562483546
  pair:
    periodicity_a_to_b: 4.471738979106021e-09
    periodicity_b_to_a: 4.5102810375396984e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: -0.20000000000000007
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_20_h_m0_05
step_cost:
  total: 4556.534421227752
  torque: 4394.90288343691
  posture: 161.63153779084254
problem_key: 45f697ed629d247f
