problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.3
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
iterations: 17
solve_time_s: 6.3856972720022895
dynamics_time_s: 1.6431211919843918
cost:
  total: 4816.360504758696
  torque: 4642.901933232535
  posture: 173.45857152616082
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.82165915888733e-08
    stance_foot_height_m: 9.821662926012831e-08
    rod_closure_m: 1.0862377664011547e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.143172895694156e-07
    average_torso_yaw_rad: 3.9934083799313125e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.7174546993973085e-13
    touchdown_foot_height_m: 6.780548345020065e-13
    impact_velocity_xy_mps: 1.5323731866745405e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.5543122344752192e-15
  worst_violation: 3.9934083799313125e-07
  forward_simulation:
    pelvis_deviation_m: 3.1472066700495635e-07
    swing_foot_deviation_m: 5.051775110724015e-06
    forward_sim_deviation_m: 5.051775110724015e-06
    integrator_steps: 112
  forward_sim_deviation_m: 5.051775110724015e-06
  periodicity_residual: 3.74733932773097e-09
  dynamics_residual_N: 0.10047637185658687
  pair:
    periodicity_a_to_b: 3.371902757010048e-09
    periodicity_b_to_a: 3.74733932773097e-09
    average_sagittal_velocity_mps: 0.5999999999999998
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_60_vy_p0_30_h_p0_10
step_cost:
  total: 4760.563114795443
  torque: 4584.408350502879
  posture: 176.1547642925637
problem_key: f5e2abcdd4ea2961
