problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.2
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
iterations: 12
solve_time_s: 9.359509349997097
dynamics_time_s: 2.560970559003181
cost:
  total: 4340.16556663857
  torque: 4188.300667246833
  posture: 151.86489939173765
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.63068885733575e-06
    stance_foot_height_m: 9.542333797227243e-07
    rod_closure_m: 1.4372070200607823e-10
    friction_cone_N: 4.391599101557881e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.85566312849205e-06
    average_torso_yaw_rad: 5.057877714180134e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.2712065676706213e-10
    touchdown_foot_height_m: 3.365626527473964e-11
    impact_velocity_xy_mps: 3.742850473997805e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.338751580235112e-13
  worst_violation: 9.85566312849205e-06
  forward_simulation:
    pelvis_deviation_m: 7.8945063448414e-06
    swing_foot_deviation_m: 5.843051435302491e-05
    forward_sim_deviation_m: 5.843051435302491e-05
    integrator_steps: 102
  forward_sim_deviation_m: 5.843051435302491e-05
  periodicity_residual: 3.1281613521727536e-08
  dynamics_residual_N: 0.5092424650337719
  pair:
    periodicity_a_to_b: 3.1281613521727536e-08
    periodicity_b_to_a: 2.2544934585866372e-08
    average_sagittal_velocity_mps: 0.8000000000000002
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_p0_20_h_m0_05
step_cost:
  total: 4400.121336828138
  torque: 4243.10572527686
  posture: 157.01561155127823
problem_key: e6df324ed902b6e6
