problem:
  speed_mps: 1.0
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
iterations: 17
solve_time_s: 2.947167457001342
dynamics_time_s: 0.9051946819599834
cost:
  total: 4469.14470828639
  torque: 4332.5505310988
  posture: 136.59417718758937
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.3788950391651076e-06
    stance_foot_height_m: 1.1022301965243897e-06
    rod_closure_m: 1.6475021347162055e-10
    friction_cone_N: 8.046159358269485e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0219410170421457e-05
    average_torso_yaw_rad: 5.576536594661691e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.7035319259449674e-11
    touchdown_foot_height_m: 5.662401103556647e-12
    impact_velocity_xy_mps: 1.0501664642059705e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.220446049250313e-16
    unit_quaternion: 1.9317880628477724e-14
  worst_violation: 1.0219410170421457e-05
  forward_simulation:
    pelvis_deviation_m: 6.756072724244953e-06
    swing_foot_deviation_m: 4.378444635192536e-05
    forward_sim_deviation_m: 4.378444635192536e-05
    integrator_steps: 102
  forward_sim_deviation_m: 4.378444635192536e-05
  periodicity_residual: 2.9383364186230665e-08
  dynamics_residual_N: 0.5597444159634
initial_guess: warm-primal-dual
problem_key: 0ee59335a8f54e4a
