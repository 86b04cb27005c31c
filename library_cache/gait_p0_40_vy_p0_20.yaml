problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.2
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
iterations: 18
solve_time_s: 6.102816149003047
dynamics_time_s: 1.4352038279175758
cost:
  total: 3820.2597245654088
  torque: 3728.7562694462044
  posture: 91.50345511920412
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0316605621174535e-07
    stance_foot_height_m: 9.774059793465906e-08
    rod_closure_m: 3.8820502368253074e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.8533951256142174e-07
    average_torso_yaw_rad: 2.835684748765579e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.9520027685710663e-14
    touchdown_foot_height_m: 4.669875597329565e-14
    impact_velocity_xy_mps: 1.0251161627460731e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1324274851176597e-14
  worst_violation: 2.835684748765579e-07
  forward_simulation:
    pelvis_deviation_m: 3.0693742419137227e-07
    swing_foot_deviation_m: 4.312515813186486e-06
    forward_sim_deviation_m: 4.312515813186486e-06
    integrator_steps: 105
  forward_sim_deviation_m: 4.312515813186486e-06
  periodicity_residual: 4.269183895289075e-09
  dynamics_residual_N: 0.07313489413966323
  pair:
    periodicity_a_to_b: 4.193414726572087e-09
    periodicity_b_to_a: 4.269183895289075e-09
    average_sagittal_velocity_mps: 0.4000000000000001
    average_lateral_velocity_mps: 0.19999999999999993
    average_sagittal_velocity_error_mps: 5.551115123125783e-17
    average_lateral_velocity_error_mps: 8.326672684688674e-17
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_20
step_cost:
  total: 3834.543260092197
  torque: 3744.573077266307
  posture: 89.97018282589052
problem_key: f332c644b46febce
