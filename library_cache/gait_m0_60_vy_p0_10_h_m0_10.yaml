problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.1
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
solve_time_s: 3.406950999997207
dynamics_time_s: 0.7910723649983993
cost:
  total: 4305.322931203263
  torque: 4161.442549063357
  posture: 143.8803821399068
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3820432951533457e-07
    stance_foot_height_m: 1.3820530934960384e-07
    rod_closure_m: 7.65822960602236e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.460005375636051e-07
    average_torso_yaw_rad: 4.234326047935057e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4539369538886394e-11
    touchdown_foot_height_m: 1.5477341630543151e-12
    impact_velocity_xy_mps: 1.3154919861757541e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.195044477408373e-14
  worst_violation: 4.234326047935057e-07
  forward_simulation:
    pelvis_deviation_m: 7.640201814551453e-08
    swing_foot_deviation_m: 1.2234429775002866e-06
    forward_sim_deviation_m: 1.2234429775002866e-06
    integrator_steps: 103
  forward_sim_deviation_m: 1.2234429775002866e-06
  periodicity_residual: 4.1921696114499696e-09
  dynamics_residual_N: 0.06200238575565109
  pair:
    periodicity_a_to_b: 4.055249802625838e-09
    periodicity_b_to_a: 4.1921696114499696e-09
    average_sagittal_velocity_mps: -0.6000000000000003
    average_lateral_velocity_mps: 0.09999999999999958
    average_sagittal_velocity_error_mps: 3.3306690738754696e-16
    average_lateral_velocity_error_mps: 4.3021142204224816e-16
initial_guess: warm-primal-dual from one step
partner: gait_m0_60_vy_m0_10_h_m0_10
step_cost:
  total: 4294.03807165804
  torque: 4149.267616188975
  posture: 144.7704554690657
problem_key: 0baaed78740669d7
