problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.0
  step_height_m: -0.05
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
iterations: 19
solve_time_s: 6.473178495005413
dynamics_time_s: 2.135960547027935
cost:
  total: 4163.842446953217
  torque: 4031.6711194611976
  posture: 132.17132749201988
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0156296480500213e-06
    stance_foot_height_m: 6.971961406601612e-07
    rod_closure_m: 1.1661904775195353e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.822005340269398e-06
    average_torso_yaw_rad: 4.7227568363765286e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.841044066124372e-11
    touchdown_foot_height_m: 3.2636740532332453e-12
    impact_velocity_xy_mps: 1.0267290490029168e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    unit_quaternion: 3.552713678800501e-15
  worst_violation: 9.822005340269398e-06
  forward_simulation:
    pelvis_deviation_m: 6.047318507637719e-06
    swing_foot_deviation_m: 2.8081484876167216e-05
    forward_sim_deviation_m: 2.8081484876167216e-05
    integrator_steps: 101
  forward_sim_deviation_m: 2.8081484876167216e-05
  periodicity_residual: 2.2309956104749062e-08
  dynamics_residual_N: 0.36525984866253225
initial_guess: warm-primal-dual
problem_key: d1f7421873b94965
