problem:
  speed_mps: -0.6
  lateral_speed_mps: 0.3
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
solve_time_s: 13.222724792001827
dynamics_time_s: 3.7317673659999855
cost:
  total: 4737.983122587744
  torque: 4575.129387916109
  posture: 162.8537346716351
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.1017956087370235e-06
    stance_foot_height_m: 2.053704559447367e-06
    rod_closure_m: 4.516128582210399e-10
    friction_cone_N: 1.934298454012669e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5634228585822494e-05
    average_torso_yaw_rad: 4.217387181292714e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.1617523348463256e-11
    touchdown_foot_height_m: 1.0773326675206363e-12
    impact_velocity_xy_mps: 5.845335066673174e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.1086244689504383e-15
  worst_violation: 1.5634228585822494e-05
  forward_simulation:
    pelvis_deviation_m: 2.367755805567536e-05
    swing_foot_deviation_m: 0.00027017914186906343
    forward_sim_deviation_m: 0.00027017914186906343
    integrator_steps: 101
  forward_sim_deviation_m: 0.00027017914186906343
  periodicity_residual: 3.639747860884057e-07
  dynamics_residual_N: 0.3413420580189097
  pair:
    periodicity_a_to_b: 3.639747860884057e-07
    periodicity_b_to_a: 2.483522010265915e-08
    average_sagittal_velocity_mps: -0.6
    average_lateral_velocity_mps: 0.2999999999999999
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_m0_60_vy_m0_30_h_p0_10
step_cost:
  total: 4818.7914446532695
  torque: 4649.047794201897
  posture: 169.74365045137262
problem_key: 46c3f4607643aed8
