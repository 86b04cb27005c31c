problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.3
  step_height_m: 0.0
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
iterations: 15
solve_time_s: 4.863760530999571
dynamics_time_s: 1.100533388009353
cost:
  total: 3940.2527071153763
  torque: 3775.774636490808
  posture: 164.4780706245686
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.9379234449112825e-07
    stance_foot_height_m: 1.8396514774726702e-07
    rod_closure_m: 1.0178902165591808e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.2091286429067666e-07
    average_torso_yaw_rad: 3.4647007773197513e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.0761301087050515e-13
    touchdown_foot_height_m: 2.8400892748692286e-14
    impact_velocity_xy_mps: 1.0474817058658478e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.3306690738754696e-14
  worst_violation: 3.4647007773197513e-07
  forward_simulation:
    pelvis_deviation_m: 1.514960669892293e-06
    swing_foot_deviation_m: 3.382043286740751e-05
    forward_sim_deviation_m: 3.382043286740751e-05
    integrator_steps: 100
  forward_sim_deviation_m: 3.382043286740751e-05
  periodicity_residual: 4.27543200842706e-09
  dynamics_residual_N: 0.30217662326162653
  pair:
    periodicity_a_to_b: 4.235719996970033e-09
    periodicity_b_to_a: 4.27543200842706e-09
    average_sagittal_velocity_mps: 0.5999999999999998
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_30
step_cost:
  total: 3974.7419200458867
  torque: 3814.1857024605465
  posture: 160.55621758534014
problem_key: e6b820719b45aee6
