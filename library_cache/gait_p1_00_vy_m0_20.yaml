problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.2
  step_height_m: 0.0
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
iterations: 11
solve_time_s: 5.423770446999697
dynamics_time_s: 1.4482143470158917
cost:
  total: 4228.5469818116235
  torque: 4076.8281648343186
  posture: 151.7188169773054
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.7116861966713923e-06
    stance_foot_height_m: 1.3982045182561742e-06
    rod_closure_m: 1.4361245526117727e-10
    friction_cone_N: 4.163352386505972e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.5786524113341e-06
    average_torso_yaw_rad: 6.363563327367941e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.858597829074663e-11
    touchdown_foot_height_m: 3.5605199344423966e-12
    impact_velocity_xy_mps: 1.1785802368768916e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0147438445073931e-13
  worst_violation: 9.5786524113341e-06
  forward_simulation:
    pelvis_deviation_m: 9.38020431143953e-06
    swing_foot_deviation_m: 7.101937797676805e-05
    forward_sim_deviation_m: 7.101937797676805e-05
    integrator_steps: 102
  forward_sim_deviation_m: 7.101937797676805e-05
  periodicity_residual: 2.7081260345340752e-08
  dynamics_residual_N: 0.6934994271813721
  pair:
    periodicity_a_to_b: 2.7081260345340752e-08
    periodicity_b_to_a: 2.2007752509267675e-08
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_p0_20
step_cost:
  total: 4206.72407529497
  torque: 4052.32951108368
  posture: 154.39456421129043
problem_key: 7d7134738b10c360
