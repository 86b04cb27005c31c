problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.1
  step_height_m: 0.1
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
solve_time_s: 5.778213659999892
dynamics_time_s: 1.5170966229852638
cost:
  total: 4760.324311708688
  torque: 4626.336984069336
  posture: 133.9873276393524
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1873008739861644e-06
    stance_foot_height_m: 2.1873007415296186e-06
    rod_closure_m: 4.2338743622138963e-10
    friction_cone_N: 2.5680389287069985e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.455751377886825e-05
    average_torso_yaw_rad: 4.840675265661842e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.745038641457091e-10
    touchdown_foot_height_m: 1.6600998353766272e-11
    impact_velocity_xy_mps: 1.986945330489931e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.496580637194711e-13
  worst_violation: 1.455751377886825e-05
  forward_simulation:
    pelvis_deviation_m: 2.4036505723883894e-05
    swing_foot_deviation_m: 0.0002860032185468172
    forward_sim_deviation_m: 0.0002860032185468172
    integrator_steps: 102
  forward_sim_deviation_m: 0.0002860032185468172
  periodicity_residual: 1.0203958584753536e-06
  dynamics_residual_N: 0.4273514381025656
  pair:
    periodicity_a_to_b: 1.0203958584753536e-06
    periodicity_b_to_a: 3.497009459785261e-08
    average_sagittal_velocity_mps: -0.8000000000000003
    average_lateral_velocity_mps: 0.10000000000000002
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_80_vy_m0_10_h_p0_10
step_cost:
  total: 4790.3893571575345
  torque: 4654.237445693655
  posture: 136.15191146387951
problem_key: 10ba8f265deaa8af
