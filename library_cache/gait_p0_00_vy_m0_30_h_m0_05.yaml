problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.3
  step_height_m: -0.05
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
iterations: 9
solve_time_s: 2.869899607998377
dynamics_time_s: 0.7610059220023686
cost:
  total: 4300.668456830872
  torque: 4185.078989042217
  posture: 115.58946778865487
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.058041062584116e-06
    stance_foot_height_m: 7.825513080941815e-07
    rod_closure_m: 1.1888989792652183e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.72785574612268e-06
    average_torso_yaw_rad: 2.785716850934022e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.406686299188018e-10
    touchdown_foot_height_m: 2.2264703969376853e-11
    impact_velocity_xy_mps: 2.5340340503027248e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.080380560684716e-13
  worst_violation: 8.72785574612268e-06
  forward_simulation:
    pelvis_deviation_m: 9.73837895268225e-06
    swing_foot_deviation_m: 0.00011321486882631602
    forward_sim_deviation_m: 0.00011321486882631602
    integrator_steps: 99
  forward_sim_deviation_m: 0.00011321486882631602
  periodicity_residual: 1.7120679984827802e-08
  dynamics_residual_N: 0.09949195715067916
  pair:
    periodicity_a_to_b: 1.7120679984827802e-08
    periodicity_b_to_a: 1.4366177580882322e-08
    average_sagittal_velocity_mps: 1.9081958235744878e-16
    average_lateral_velocity_mps: -0.30000000000000016
    average_sagittal_velocity_error_mps: 1.9081958235744878e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_p0_30_h_m0_05
step_cost:
  total: 4470.952526583884
  torque: 4352.7900710743515
  posture: 118.16245550953188
problem_key: 96643f6c5e17f4ca
