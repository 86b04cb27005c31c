problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.3
  step_height_m: 0.1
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
iterations: 15
solve_time_s: 9.303113306996238
dynamics_time_s: 3.0776402050614706
cost:
  total: 5143.781234382399
  torque: 4952.937923754894
  posture: 190.8433106275055
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.025593009257533e-06
    stance_foot_height_m: 2.3444276279760423e-06
    rod_closure_m: 3.541703597065293e-10
    friction_cone_N: 8.074934874355236e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.27709690174451e-05
    average_torso_yaw_rad: 6.589139667700569e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.125167038361628e-11
    touchdown_foot_height_m: 6.25481610949663e-12
    impact_velocity_xy_mps: 7.319522765669717e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.3073986337985843e-12
  worst_violation: 1.27709690174451e-05
  forward_simulation:
    pelvis_deviation_m: 1.386989245408764e-05
    swing_foot_deviation_m: 3.9394364415468155e-05
    forward_sim_deviation_m: 3.9394364415468155e-05
    integrator_steps: 103
  forward_sim_deviation_m: 3.9394364415468155e-05
  periodicity_residual: 2.3300915419355306e-08
  dynamics_residual_N: 0.6818248623889112
  pair:
    periodicity_a_to_b: 1.8181120609028767e-08
    periodicity_b_to_a: 2.3300915419355306e-08
    average_sagittal_velocity_mps: 1.0000000000000009
    average_lateral_velocity_mps: 0.3
    average_sagittal_velocity_error_mps: 8.881784197001252e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_30_h_p0_10
step_cost:
  total: 5186.247552657826
  torque: 4999.887485892723
  posture: 186.36006676510365
problem_key: 241f87a5e7de3416
