problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.2
  step_height_m: -0.1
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
iterations: 17
solve_time_s: 5.4847194440008025
dynamics_time_s: 1.2848102820353233
cost:
  total: 4500.544954314715
  torque: 4347.315996611191
  posture: 153.22895770352423
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6044061841580248e-07
    stance_foot_height_m: 1.2251649876560133e-07
    rod_closure_m: 9.441181170188884e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1403061914281914e-07
    average_torso_yaw_rad: 3.3449522174344194e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.962706541126075e-13
    touchdown_foot_height_m: 1.6707468741827824e-13
    impact_velocity_xy_mps: 9.378053455327828e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.9984014443252818e-15
  worst_violation: 3.3449522174344194e-07
  forward_simulation:
    pelvis_deviation_m: 5.854093460420128e-07
    swing_foot_deviation_m: 1.0839968088554202e-05
    forward_sim_deviation_m: 1.0839968088554202e-05
    integrator_steps: 104
  forward_sim_deviation_m: 1.0839968088554202e-05
  periodicity_residual: 4.300102274257256e-09
  dynamics_residual_N: 0.1631846524555023
  pair:
    periodicity_a_to_b: 4.253017271693693e-09
    periodicity_b_to_a: 4.300102274257256e-09
    average_sagittal_velocity_mps: 0.6
    average_lateral_velocity_mps: 0.19999999999999996
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_m0_20_h_m0_10
step_cost:
  total: 4443.366457065931
  torque: 4295.561690154993
  posture: 147.80476691093813
problem_key: f88650ff279b0d78
