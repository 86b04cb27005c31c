problem:
  speed_mps: 0.6
  lateral_speed_mps: -0.1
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
iterations: 14
solve_time_s: 10.907516207000299
dynamics_time_s: 3.0676329509733478
cost:
  total: 3861.0198185083145
  torque: 3731.4302913148686
  posture: 129.5895271934463
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1342676255892146e-06
    stance_foot_height_m: 9.013247821917925e-07
    rod_closure_m: 1.3456580294501919e-10
    friction_cone_N: 8.359205497662193e-08
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.699537430332689e-06
    average_torso_yaw_rad: 5.039451786122487e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3860488470922823e-12
    touchdown_foot_height_m: 9.812491097438425e-12
    impact_velocity_xy_mps: 5.346839082598365e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.7502665983215593e-11
  worst_violation: 9.699537430332689e-06
  forward_simulation:
    pelvis_deviation_m: 8.393859611126188e-06
    swing_foot_deviation_m: 5.0389692054668185e-05
    forward_sim_deviation_m: 5.0389692054668185e-05
    integrator_steps: 100
  forward_sim_deviation_m: 5.0389692054668185e-05
  periodicity_residual: 2.590642456112846e-08
  dynamics_residual_N: 0.49779802894272684
  pair:
    periodicity_a_to_b: 2.590642456112846e-08
    periodicity_b_to_a: 2.210536464986035e-08
    average_sagittal_velocity_mps: 0.5999999999999922
    average_lateral_velocity_mps: -0.09999999999999849
    average_sagittal_velocity_error_mps: 7.771561172376096e-15
    average_lateral_velocity_error_mps: 1.5126788710517758e-15
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_p0_10
step_cost:
  total: 3863.8462699488477
  torque: 3732.26191712971
  posture: 131.58435281913782
problem_key: aaf4f25223187e46
