problem:
  speed_mps: -0.5
  lateral_speed_mps: -0.3
  step_height_m: -0.1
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
iterations: 12
solve_time_s: 3.7194719160033856
dynamics_time_s: 1.0975791120145004
cost:
  total: 4382.562445084799
  torque: 4226.043978291515
  posture: 156.51846679328497
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.197020947449559e-06
    stance_foot_height_m: 1.8577402782979369e-06
    rod_closure_m: 2.2423773948787584e-10
    friction_cone_N: 4.777212865497701e-10
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.3686548401778892e-05
    average_torso_yaw_rad: 1.9171122337627994e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.840094544157558e-13
    touchdown_foot_height_m: 8.093248293761235e-13
    impact_velocity_xy_mps: 6.824055209797564e-14
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.774758283725532e-15
  worst_violation: 1.3686548401778892e-05
  forward_simulation:
    pelvis_deviation_m: 1.6203410758172146e-05
    swing_foot_deviation_m: 0.00018051573562075533
    forward_sim_deviation_m: 0.00018051573562075533
    integrator_steps: 99
  forward_sim_deviation_m: 0.00018051573562075533
  periodicity_residual: 3.016958490809074e-07
  dynamics_residual_N: 0.49387676690233917
  pair:
    periodicity_a_to_b: 7.639429550065913e-08
    periodicity_b_to_a: 3.016958490809074e-07
    average_sagittal_velocity_mps: -0.5
    average_lateral_velocity_mps: -0.2999999999999998
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m0_50_vy_p0_30_h_m0_10
step_cost:
  total: 4452.294801736628
  torque: 4296.299043535217
  posture: 155.99575820141155
problem_key: 3280a710f9783772
