problem:
  speed_mps: -1.0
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
iterations: 15
solve_time_s: 4.020588822000718
dynamics_time_s: 0.9706133370418684
cost:
  total: 4066.213204340654
  torque: 3917.3945959760713
  posture: 148.81860836458287
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0369896114313946e-07
    stance_foot_height_m: 2.0370119988705193e-07
    rod_closure_m: 5.7688964716362534e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4384346700892648e-07
    average_torso_yaw_rad: 2.40277818089156e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.7262063842984893e-11
    touchdown_foot_height_m: 2.4972940382284037e-12
    impact_velocity_xy_mps: 1.3578877605668893e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.8962609260597674e-13
  worst_violation: 2.40277818089156e-07
  forward_simulation:
    pelvis_deviation_m: 4.3650419003443663e-07
    swing_foot_deviation_m: 2.0566189939916207e-06
    forward_sim_deviation_m: 2.0566189939916207e-06
    integrator_steps: 102
  forward_sim_deviation_m: 2.0566189939916207e-06
  periodicity_residual: 4.3118099091188355e-09
  dynamics_residual_N: 0.09910741732846162
  pair:
    periodicity_a_to_b: 4.00862107396982e-09
    periodicity_b_to_a: 4.3118099091188355e-09
    average_sagittal_velocity_mps: -0.9999999999999994
    average_lateral_velocity_mps: 0.20000000000000046
    average_sagittal_velocity_error_mps: 5.551115123125783e-16
    average_lateral_velocity_error_mps: 4.440892098500626e-16
initial_guess: warm-primal-dual
partner: gait_m1_00_vy_m0_20
step_cost:
  total: 4092.2079168451714
  torque: 3940.0516839802553
  posture: 152.15623286491626
problem_key: bf1b69bf17531735
