problem:
  speed_mps: -1.0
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
    exact_mu_init: 0.0001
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
iterations: 54
solve_time_s: 14.538947701000325
dynamics_time_s: 9.923336191985982
cost:
  total: 3976.869285614972
  torque: 3861.3181446986696
  posture: 115.55114091630227
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.401486432771551e-05
    stance_foot_height_m: 1.2145212898058422e-05
    rod_closure_m: 7.850031735756602e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 6.735740320207295e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.080491559339332e-05
    average_torso_yaw_rad: 1.2194495775208307e-06
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1927762129990449e-12
    touchdown_foot_height_m: 4.544663256833559e-12
    impact_velocity_xy_mps: 3.162989870020283e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 5.418110404775689e-12
  worst_violation: 8.080491559339332e-05
  forward_simulation:
    pelvis_deviation_m: 0.00019223989996214246
    swing_foot_deviation_m: 0.002450617644190603
    forward_sim_deviation_m: 0.002450617644190603
    integrator_steps: 191
  forward_sim_deviation_m: 0.002450617644190603
  periodicity_residual: 3.8255998369152167e-10
  dynamics_residual_N: 4.874075427228824
initial_guess: warm-primal-dual
problem_key: c1bb3b0f0e07508e
