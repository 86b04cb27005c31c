problem:
  speed_mps: -1.0
  lateral_speed_mps: 0.0
  step_height_m: 0.1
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
iterations: 13
solve_time_s: 2.226641565001046
dynamics_time_s: 0.6865033860231051
cost:
  total: 4886.563114541697
  torque: 4756.722363661053
  posture: 129.84075088064372
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7261681893587788e-07
    stance_foot_height_m: 1.5917867826620302e-07
    rod_closure_m: 1.6311463291174277e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.686137478213783e-07
    average_torso_yaw_rad: 2.25974787866276e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.4368838552719597e-10
    touchdown_foot_height_m: 2.325276082792982e-11
    impact_velocity_xy_mps: 1.7325979193016927e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.220446049250313e-16
    unit_quaternion: 9.79438752324313e-13
  worst_violation: 2.25974787866276e-07
  forward_simulation:
    pelvis_deviation_m: 1.8084837834987628e-07
    swing_foot_deviation_m: 5.250607112336315e-06
    forward_sim_deviation_m: 5.250607112336315e-06
    integrator_steps: 101
  forward_sim_deviation_m: 5.250607112336315e-06
  periodicity_residual: 3.9878966795470205e-09
  dynamics_residual_N: 0.08963862251351884
initial_guess: warm-primal-dual
problem_key: e9a7fcf9f7ce86ca
