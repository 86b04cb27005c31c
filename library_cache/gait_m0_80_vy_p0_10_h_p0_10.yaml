problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.1
  step_height_m: 0.1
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
solve_time_s: 10.303920571997878
dynamics_time_s: 2.573749312039581
cost:
  total: 4745.333829329838
  torque: 4610.483810871534
  posture: 134.8500184583042
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5585948111296322e-07
    stance_foot_height_m: 1.1895155320462703e-07
    rod_closure_m: 1.4239398549165116e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.4535296745805263e-07
    average_torso_yaw_rad: 4.777381257302718e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.6342734677459845e-11
    touchdown_foot_height_m: 3.1860902804936586e-12
    impact_velocity_xy_mps: 1.3065284965030344e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.440892098500626e-15
  worst_violation: 4.777381257302718e-07
  forward_simulation:
    pelvis_deviation_m: 2.775439572601718e-07
    swing_foot_deviation_m: 4.529574592212739e-06
    forward_sim_deviation_m: 4.529574592212739e-06
    integrator_steps: 106
  forward_sim_deviation_m: 4.529574592212739e-06
  periodicity_residual: 3.93581545132804e-09
  dynamics_residual_N: 0.07208690509338567
  pair:
    periodicity_a_to_b: 3.8658828360738084e-09
    periodicity_b_to_a: 3.93581545132804e-09
    average_sagittal_velocity_mps: -0.8000000000000002
    average_lateral_velocity_mps: 0.10000000000000003
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_80_vy_m0_10_h_p0_10
step_cost:
  total: 4775.59945451908
  torque: 4638.135381851127
  posture: 137.46407266795305
problem_key: ae849a9ca275d06c
