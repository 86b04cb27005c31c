problem:
  speed_mps: 0.5
  lateral_speed_mps: -0.3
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
iterations: 9
solve_time_s: 2.8555500689981272
dynamics_time_s: 0.8203006189869484
cost:
  total: 4790.376736734518
  torque: 4637.526897097279
  posture: 152.8498396372388
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.7275016253196513e-06
    stance_foot_height_m: 1.966106926501454e-06
    rod_closure_m: 2.6455060364583005e-10
    friction_cone_N: 2.2374641492413205e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1642239845679436e-05
    average_torso_yaw_rad: 3.9419400200621513e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.702835256254206e-11
    touchdown_foot_height_m: 3.969413686633061e-11
    impact_velocity_xy_mps: 7.869254137204962e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0047518372857667e-12
  worst_violation: 1.1642239845679436e-05
  forward_simulation:
    pelvis_deviation_m: 1.711321598171363e-05
    swing_foot_deviation_m: 0.0001170967091614226
    forward_sim_deviation_m: 0.0001170967091614226
    integrator_steps: 102
  forward_sim_deviation_m: 0.0001170967091614226
  periodicity_residual: 2.0334702366398005e-08
  dynamics_residual_N: 0.6385091885043934
  pair:
    periodicity_a_to_b: 2.0334702366398005e-08
    periodicity_b_to_a: 1.5598998981403156e-08
    average_sagittal_velocity_mps: 0.4999999999999676
    average_lateral_velocity_mps: -0.30000000000000815
    average_sagittal_velocity_error_mps: 3.241851231905457e-14
    average_lateral_velocity_error_mps: 8.1601392309949e-15
initial_guess: warm-primal-dual
partner: gait_p0_50_vy_p0_30_h_p0_10
step_cost:
  total: 4713.933119011144
  torque: 4558.916312681825
  posture: 155.01680632931945
problem_key: 764d27582b759c94
