problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.1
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
iterations: 23
solve_time_s: 14.651746294999612
dynamics_time_s: 3.7864589409946348
cost:
  total: 3704.6664743426027
  torque: 3600.997776595272
  posture: 103.6686977473309
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2408783663375722e-06
    stance_foot_height_m: 3.7454670817616e-07
    rod_closure_m: 1.3940937293455136e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.157205823145076e-06
    average_torso_yaw_rad: 2.670615904102106e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.915393160112319e-11
    touchdown_foot_height_m: 2.688085865010237e-12
    impact_velocity_xy_mps: 3.5606118747866233e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.212363542890671e-13
  worst_violation: 9.157205823145076e-06
  forward_simulation:
    pelvis_deviation_m: 8.821873343642667e-06
    swing_foot_deviation_m: 8.792683755146068e-05
    forward_sim_deviation_m: 8.792683755146068e-05
    integrator_steps: 101
  forward_sim_deviation_m: 8.792683755146068e-05
  periodicity_residual: 1.6010332948290795e-07
  dynamics_residual_N: 0.17938517503312923
  pair:
    periodicity_a_to_b: 3.347453603197437e-08
    periodicity_b_to_a: 1.6010332948290795e-07
    average_sagittal_velocity_mps: -0.4000000000000002
    average_lateral_velocity_mps: 0.09999999999999956
    average_sagittal_velocity_error_mps: 1.6653345369377348e-16
    average_lateral_velocity_error_mps: 4.440892098500626e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_m0_10
step_cost:
  total: 3721.9247711773987
  torque: 3615.9032876391193
  posture: 106.02148353827961
problem_key: fb87437a36125e14
