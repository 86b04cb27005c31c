problem:
  speed_mps: 0.8
  lateral_speed_mps: 0.2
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
iterations: 13
solve_time_s: 10.335085149003135
dynamics_time_s: 3.134371131993248
cost:
  total: 4912.156339680883
  torque: 4751.676121977169
  posture: 160.48021770371395
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.236132673611891e-06
    stance_foot_height_m: 1.8801247223185213e-06
    rod_closure_m: 3.1496949493003967e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.2448179952872226e-05
    average_torso_yaw_rad: 5.897282136756166e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.425984873047877e-11
    touchdown_foot_height_m: 5.8709564987324825e-12
    impact_velocity_xy_mps: 1.0029888031226619e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.731148640577885e-13
  worst_violation: 1.2448179952872226e-05
  forward_simulation:
    pelvis_deviation_m: 1.2749216740312858e-05
    swing_foot_deviation_m: 4.292589111012642e-05
    forward_sim_deviation_m: 4.292589111012642e-05
    integrator_steps: 101
  forward_sim_deviation_m: 4.292589111012642e-05
  periodicity_residual: 2.1825887319693038e-08
  dynamics_residual_N: 0.5080890695974922
  pair:
    periodicity_a_to_b: 1.8361055342808186e-08
    periodicity_b_to_a: 2.1825887319693038e-08
    average_sagittal_velocity_mps: 0.8000000000000008
    average_lateral_velocity_mps: 0.19999999999999843
    average_sagittal_velocity_error_mps: 7.771561172376096e-16
    average_lateral_velocity_error_mps: 1.582067810090848e-15
initial_guess: warm-primal-dual
partner: gait_p0_80_vy_m0_20_h_p0_10
step_cost:
  total: 4932.8732540970705
  torque: 4776.519241088081
  posture: 156.35401300898974
problem_key: 4d4227cefba8806c
