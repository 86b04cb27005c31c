problem:
  speed_mps: 0.3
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
iterations: 39
solve_time_s: 12.33279177400027
dynamics_time_s: 7.469111025001894
cost:
  total: 3509.5202970510854
  torque: 3420.1714120978027
  posture: 89.34888495328268
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.566916023967531e-06
    stance_foot_height_m: 3.281794942557037e-06
    rod_closure_m: 2.3241353286351796e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.209926515443574e-05
    average_torso_yaw_rad: 4.115842244984975e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.5584346691437438e-12
    touchdown_foot_height_m: 1.6950538195281695e-12
    impact_velocity_xy_mps: 1.1931858973079912e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.453903829608862e-12
  worst_violation: 8.209926515443574e-05
  forward_simulation:
    pelvis_deviation_m: 0.0001644033100736181
    swing_foot_deviation_m: 0.00263841585700109
    forward_sim_deviation_m: 0.00263841585700109
    integrator_steps: 183
  forward_sim_deviation_m: 0.00263841585700109
  periodicity_residual: 1.4538015236098545e-10
  dynamics_residual_N: 1.6816676369150425
initial_guess: warm-primal-dual
problem_key: c45583dfe975163c
