problem:
  speed_mps: -1.0
  lateral_speed_mps: -0.2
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
iterations: 14
solve_time_s: 3.395126071998675
dynamics_time_s: 0.765267867995135
cost:
  total: 4562.965235710504
  torque: 4398.321464665223
  posture: 164.64377104528202
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3368938554803034e-07
    stance_foot_height_m: 1.317006193615744e-07
    rod_closure_m: 1.1015033329897506e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.0152499865157792e-07
    average_torso_yaw_rad: 2.3393854822273755e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.466134852121037e-12
    touchdown_foot_height_m: 8.282541319459824e-13
    impact_velocity_xy_mps: 1.063947194235304e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.440892098500626e-16
  worst_violation: 2.3393854822273755e-07
  forward_simulation:
    pelvis_deviation_m: 1.4885003040787274e-07
    swing_foot_deviation_m: 1.8169824015282332e-06
    forward_sim_deviation_m: 1.8169824015282332e-06
    integrator_steps: 95
  forward_sim_deviation_m: 1.8169824015282332e-06
  periodicity_residual: 3.989263253068032e-09
  dynamics_residual_N: 0.09617022679782394
  pair:
    periodicity_a_to_b: 3.989263253068032e-09
    periodicity_b_to_a: 3.6818782467307187e-09
    average_sagittal_velocity_mps: -1.0
    average_lateral_velocity_mps: -0.19999999999999998
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_p0_20_h_m0_10
step_cost:
  total: 4589.536240403662
  torque: 4425.2666537843015
  posture: 164.26958661936115
problem_key: e506209baac1d166
