problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.1
  step_height_m: 0.05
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
iterations: 16
solve_time_s: 12.163693301998137
dynamics_time_s: 3.2848839229845908
cost:
  total: 4150.785373466981
  torque: 4039.086597497255
  posture: 111.69877596972492
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.464102133960643e-06
    stance_foot_height_m: 8.21646314028146e-07
    rod_closure_m: 2.3647328539766477e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.0231372535952401e-05
    average_torso_yaw_rad: 3.09885698128947e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.11876174933548e-12
    touchdown_foot_height_m: 2.0760754226856193e-12
    impact_velocity_xy_mps: 8.347014052167978e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.9340085088970227e-13
  worst_violation: 1.0231372535952401e-05
  forward_simulation:
    pelvis_deviation_m: 1.3395095696931109e-05
    swing_foot_deviation_m: 0.00013349262688282278
    forward_sim_deviation_m: 0.00013349262688282278
    integrator_steps: 101
  forward_sim_deviation_m: 0.00013349262688282278
  periodicity_residual: 6.610091451975109e-08
  dynamics_residual_N: 0.20274407987617593
  pair:
    periodicity_a_to_b: 4.0411280766150526e-08
    periodicity_b_to_a: 6.610091451975109e-08
    average_sagittal_velocity_mps: -0.39999999999999536
    average_lateral_velocity_mps: 0.10000000000000256
    average_sagittal_velocity_error_mps: 4.6629367034256575e-15
    average_lateral_velocity_error_mps: 2.55351295663786e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_m0_10_h_p0_05
step_cost:
  total: 4184.771021401571
  torque: 4069.4281856614475
  posture: 115.34283574012265
problem_key: 32cbbe7bfe17a14d
