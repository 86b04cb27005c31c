problem:
  speed_mps: 0.0
  step_time_s: 0.4
  num_knots: 16
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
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
    warm_start_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 58
solve_time_s: 10.29305127499947
dynamics_time_s: 2.4459251269995548
cost:
  total: 3522.4764960054827
  torque: 3459.070042721311
  posture: 63.40645328417163
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 6.724844122035778e-06
    stance_foot_height_m: 2.440757338850741e-06
    rod_closure_m: 2.0353063678868466e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.116013944072763e-05
    average_torso_yaw_rad: 3.683562265544601e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.945673069912311e-11
    touchdown_foot_height_m: 2.674298282823173e-12
    impact_velocity_xy_mps: 6.415490361177945e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 6.591949208711867e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 7.51532169829261e-12
  worst_violation: 7.116013944072763e-05
  forward_simulation:
    pelvis_deviation_m: 0.00018243586110287455
    swing_foot_deviation_m: 0.0022266635143062415
    forward_sim_deviation_m: 0.0022266635143062415
    integrator_steps: 201
  forward_sim_deviation_m: 0.0022266635143062415
  periodicity_residual: 6.41393604894347e-11
  dynamics_residual_N: 1.161484347753742
initial_guess: cold, touchdown-only first
problem_key: e88b5c23ad539d87
