problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.2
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
solve_time_s: 6.9613359040013165
dynamics_time_s: 1.7395447389499168
cost:
  total: 3758.891461407855
  torque: 3666.9917642426735
  posture: 91.89969716518172
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0961657438690597e-07
    stance_foot_height_m: 7.920408907208243e-08
    rod_closure_m: 4.0532466272225065e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.749735796650523e-07
    average_torso_yaw_rad: 2.7105630406106147e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.859241893794959e-11
    touchdown_foot_height_m: 7.274139623980602e-12
    impact_velocity_xy_mps: 1.2854967090802916e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.566480444305853e-12
  worst_violation: 2.7105630406106147e-07
  forward_simulation:
    pelvis_deviation_m: 1.3367600504095047e-07
    swing_foot_deviation_m: 7.660460929817567e-07
    forward_sim_deviation_m: 7.660460929817567e-07
    integrator_steps: 105
  forward_sim_deviation_m: 7.660460929817567e-07
  periodicity_residual: 4.370843298406868e-09
  dynamics_residual_N: 0.07288902540410191
  pair:
    periodicity_a_to_b: 4.370843298406868e-09
    periodicity_b_to_a: 4.157666322335274e-09
    average_sagittal_velocity_mps: -0.3999999999999999
    average_lateral_velocity_mps: -0.20000000000000073
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 7.216449660063518e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_20
step_cost:
  total: 3728.6073735956943
  torque: 3637.725939619593
  posture: 90.88143397610133
problem_key: 279db26a5bfd5425
