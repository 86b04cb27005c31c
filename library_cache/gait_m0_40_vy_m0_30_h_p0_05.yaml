problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.3
  step_height_m: 0.05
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
iterations: 21
solve_time_s: 10.965552980997018
dynamics_time_s: 2.872875924971595
cost:
  total: 4298.215038681054
  torque: 4190.789196884635
  posture: 107.42584179641847
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1396725244083861e-07
    stance_foot_height_m: 8.552586371751714e-08
    rod_closure_m: 7.012690428354063e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.7746772680421802e-07
    average_torso_yaw_rad: 2.810921489863373e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.310086715546996e-11
    touchdown_foot_height_m: 7.60395912902112e-12
    impact_velocity_xy_mps: 9.492554312040546e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.375077994860476e-14
  worst_violation: 2.810921489863373e-07
  forward_simulation:
    pelvis_deviation_m: 1.928376191602308e-07
    swing_foot_deviation_m: 8.927060562444198e-07
    forward_sim_deviation_m: 8.927060562444198e-07
    integrator_steps: 108
  forward_sim_deviation_m: 8.927060562444198e-07
  periodicity_residual: 3.920548330427209e-09
  dynamics_residual_N: 0.08874162466288382
  pair:
    periodicity_a_to_b: 3.920548330427209e-09
    periodicity_b_to_a: 3.722483987722569e-09
    average_sagittal_velocity_mps: -0.3999999999999999
    average_lateral_velocity_mps: -0.3000000000000001
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_30_h_p0_05
step_cost:
  total: 4171.536399439057
  torque: 4066.752360711514
  posture: 104.78403872754306
problem_key: c6bf857fc4ee2017
