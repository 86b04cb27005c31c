problem:
  speed_mps: 1.0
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
iterations: 23
solve_time_s: 3.3575396169999294
dynamics_time_s: 0.8125958790010372
cost:
  total: 4125.4529911234995
  torque: 3962.7138613648417
  posture: 162.73912975865753
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.074133190765881e-05
    stance_foot_height_m: 1.1175766743885818e-05
    rod_closure_m: 3.3956404354995584e-10
    friction_cone_N: 7.357447298073083e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 8.27194399618536e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 5.694042911244888e-05
    average_torso_yaw_rad: 8.326826449796959e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.34471285145151e-13
    touchdown_foot_height_m: 4.5437265061565313e-13
    impact_velocity_xy_mps: 2.5817507853798105e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.1049828546892968e-13
  worst_violation: 8.27194399618536e-05
  forward_simulation:
    pelvis_deviation_m: 8.256878644895079e-05
    swing_foot_deviation_m: 0.0014825175481303504
    forward_sim_deviation_m: 0.0014825175481303504
    integrator_steps: 189
  forward_sim_deviation_m: 0.0014825175481303504
  periodicity_residual: 2.2605917138207587e-11
  dynamics_residual_N: 3.3072570366909204
initial_guess: warm-primal-dual
problem_key: 41136a6c29a6bfe9
