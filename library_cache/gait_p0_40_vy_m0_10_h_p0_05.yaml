problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.1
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
iterations: 15
solve_time_s: 3.591374019997602
dynamics_time_s: 0.8612408109838725
cost:
  total: 4194.997911059999
  torque: 4080.2142044533607
  posture: 114.78370660663796
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.370064712159841e-08
    stance_foot_height_m: 6.409780752697491e-08
    rod_closure_m: 5.7847948653488857e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2568498906115278e-07
    average_torso_yaw_rad: 3.1232816551790554e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8322707211124044e-12
    touchdown_foot_height_m: 3.0742769441260975e-13
    impact_velocity_xy_mps: 1.4056221464553431e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5765166949677223e-13
  worst_violation: 3.1232816551790554e-07
  forward_simulation:
    pelvis_deviation_m: 2.0934690215733265e-07
    swing_foot_deviation_m: 3.482882423615735e-06
    forward_sim_deviation_m: 3.482882423615735e-06
    integrator_steps: 110
  forward_sim_deviation_m: 3.482882423615735e-06
  periodicity_residual: 4.063398950648889e-09
  dynamics_residual_N: 0.05058111212754213
  pair:
    periodicity_a_to_b: 4.018263055627358e-09
    periodicity_b_to_a: 4.063398950648889e-09
    average_sagittal_velocity_mps: 0.40000000000000063
    average_lateral_velocity_mps: -0.10000000000000003
    average_sagittal_velocity_error_mps: 6.106226635438361e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_p0_10_h_p0_05
step_cost:
  total: 4183.962779083637
  torque: 4066.743564612614
  posture: 117.21921447102251
problem_key: 817d137dfd88f83f
