problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.3
  step_height_m: 0.0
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
iterations: 11
solve_time_s: 2.897555404000741
dynamics_time_s: 0.8124554629757768
cost:
  total: 3992.5656132201343
  torque: 3892.3419813699616
  posture: 100.22363185017278
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.707483522560895e-06
    stance_foot_height_m: 5.465356176098668e-07
    rod_closure_m: 1.520802372922958e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.54510933360263e-06
    average_torso_yaw_rad: 2.753685027151451e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.385254926923343e-13
    touchdown_foot_height_m: 1.0037387587757962e-12
    impact_velocity_xy_mps: 4.5082049204836494e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.88640247656258e-12
  worst_violation: 9.54510933360263e-06
  forward_simulation:
    pelvis_deviation_m: 1.0907817359390436e-05
    swing_foot_deviation_m: 9.398466834555952e-05
    forward_sim_deviation_m: 9.398466834555952e-05
    integrator_steps: 100
  forward_sim_deviation_m: 9.398466834555952e-05
  periodicity_residual: 3.4907937762618246e-08
  dynamics_residual_N: 0.20520404250263624
  pair:
    periodicity_a_to_b: 3.4907937762618246e-08
    periodicity_b_to_a: 1.4483968802103675e-08
    average_sagittal_velocity_mps: 0.20000000000000037
    average_lateral_velocity_mps: -0.3000000000000001
    average_sagittal_velocity_error_mps: 3.608224830031759e-16
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_30
step_cost:
  total: 3985.967811974725
  torque: 3885.669835478039
  posture: 100.29797649668603
problem_key: d26f1e45bee45dc1
