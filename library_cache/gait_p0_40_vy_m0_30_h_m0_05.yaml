problem:
  speed_mps: 0.4
  lateral_speed_mps: -0.3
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
iterations: 19
solve_time_s: 5.041593450005166
dynamics_time_s: 1.3697734399320325
cost:
  total: 4232.382988340241
  torque: 4123.0225444441085
  posture: 109.3604438961338
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.993564950572242e-08
    stance_foot_height_m: 7.110424821155092e-08
    rod_closure_m: 4.827227506609688e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 4.700073144720565e-08
    average_torso_yaw_rad: 2.0922277259435504e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.475053630227564e-13
    touchdown_foot_height_m: 3.592057207235655e-13
    impact_velocity_xy_mps: 8.287643141202672e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.440892098500626e-16
  worst_violation: 2.0922277259435504e-07
  forward_simulation:
    pelvis_deviation_m: 1.7762088214096735e-07
    swing_foot_deviation_m: 1.109110407521152e-06
    forward_sim_deviation_m: 1.109110407521152e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.109110407521152e-06
  periodicity_residual: 4.250677143602388e-09
  dynamics_residual_N: 0.06682428912722216
  pair:
    periodicity_a_to_b: 4.250677143602388e-09
    periodicity_b_to_a: 4.138533404862699e-09
    average_sagittal_velocity_mps: 0.39999999999999986
    average_lateral_velocity_mps: -0.30000000000000004
    average_sagittal_velocity_error_mps: 1.6653345369377348e-16
    average_lateral_velocity_error_mps: 5.551115123125783e-17
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_p0_30_h_m0_05
step_cost:
  total: 4358.61069168942
  torque: 4246.600738493044
  posture: 112.0099531963753
problem_key: ad81e8e7dd960066
