problem:
  speed_mps: 0.5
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
iterations: 27
solve_time_s: 7.081840399005159
dynamics_time_s: 1.7844733460224234
cost:
  total: 4335.939045308036
  torque: 4178.04218713709
  posture: 157.8968581709455
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.760852798772589e-08
    stance_foot_height_m: 7.645445178339205e-08
    rod_closure_m: 6.618516845691147e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0126268400934005e-07
    average_torso_yaw_rad: 2.611494356110104e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0228729377502634e-11
    touchdown_foot_height_m: 2.4409918530921004e-12
    impact_velocity_xy_mps: 9.423267721686557e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.8207657603852567e-14
  worst_violation: 2.611494356110104e-07
  forward_simulation:
    pelvis_deviation_m: 2.3088630794199577e-07
    swing_foot_deviation_m: 3.5441542940660646e-06
    forward_sim_deviation_m: 3.5441542940660646e-06
    integrator_steps: 111
  forward_sim_deviation_m: 3.5441542940660646e-06
  periodicity_residual: 4.140071840907922e-09
  dynamics_residual_N: 0.06013815537983902
  pair:
    periodicity_a_to_b: 3.9828673692454686e-09
    periodicity_b_to_a: 4.140071840907922e-09
    average_sagittal_velocity_mps: 0.4999999999999944
    average_lateral_velocity_mps: -0.3000000000000011
    average_sagittal_velocity_error_mps: 5.6066262743570405e-15
    average_lateral_velocity_error_mps: 1.1102230246251565e-15
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_p0_30_h_p0_05
step_cost:
  total: 4275.310786190708
  torque: 4113.8754943465
  posture: 161.43529184420845
problem_key: 96630ed02e8a2678
