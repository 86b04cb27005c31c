problem:
  speed_mps: -0.9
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
iterations: 23
solve_time_s: 8.604777454000214
dynamics_time_s: 4.728687850002643
cost:
  total: 3878.5513763258878
  torque: 3763.653393447559
  posture: 114.89798287832846
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.4198399986650205e-05
    stance_foot_height_m: 1.1977443272845334e-05
    rod_closure_m: 6.854650180798671e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 3.167817053040256e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.069047477363263e-05
    average_torso_yaw_rad: 1.3034479475610133e-06
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.8130358457864457e-12
    touchdown_foot_height_m: 7.0014133379814325e-12
    impact_velocity_xy_mps: 4.5900065415160896e-09
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.4432899320127035e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 6.112466088836754e-11
  worst_violation: 8.069047477363263e-05
  forward_simulation:
    pelvis_deviation_m: 0.00020384996041076495
    swing_foot_deviation_m: 0.002515022391262139
    forward_sim_deviation_m: 0.002515022391262139
    integrator_steps: 180
  forward_sim_deviation_m: 0.002515022391262139
  periodicity_residual: 4.881264281664244e-09
  dynamics_residual_N: 5.07141748955533
initial_guess: warm-primal-dual
problem_key: ed345f722f95e5c5
