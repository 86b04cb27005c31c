problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.1
  step_height_m: -0.05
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
iterations: 16
solve_time_s: 3.9739500689975102
dynamics_time_s: 0.9301185250005801
cost:
  total: 4070.365004519595
  torque: 3956.2343728401434
  posture: 114.13063167945181
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.591928061547517e-08
    stance_foot_height_m: 7.708351917184997e-08
    rod_closure_m: 4.791744778742668e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0595120312264235e-07
    average_torso_yaw_rad: 2.5513556775949575e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.728698213268087e-13
    touchdown_foot_height_m: 6.16243167606001e-13
    impact_velocity_xy_mps: 2.782596375539015e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.552846822823085e-12
  worst_violation: 2.5513556775949575e-07
  forward_simulation:
    pelvis_deviation_m: 1.5611717590929963e-07
    swing_foot_deviation_m: 2.1734374634345307e-06
    forward_sim_deviation_m: 2.1734374634345307e-06
    integrator_steps: 111
  forward_sim_deviation_m: 2.1734374634345307e-06
  periodicity_residual: 4.451637058977553e-09
  dynamics_residual_N: 0.07024753118939131
  pair:
    periodicity_a_to_b: 4.451637058977553e-09
    periodicity_b_to_a: 4.4121094555649165e-09
    average_sagittal_velocity_mps: 0.40000000000000535
    average_lateral_velocity_mps: -0.09999999999999808
    average_sagittal_velocity_error_mps: 5.329070518200751e-15
    average_lateral_velocity_error_mps: 1.9290125052862095e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_40_vy_p0_10_h_m0_05
step_cost:
  total: 4107.420845741972
  torque: 3990.168019222557
  posture: 117.25282651941502
problem_key: f1b1b1dc4c1af1a0
