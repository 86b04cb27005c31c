problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.1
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
iterations: 13
solve_time_s: 3.636673854998662
dynamics_time_s: 1.0290192969478085
cost:
  total: 3763.380115719231
  torque: 3697.503969160138
  posture: 65.87614655909334
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.0413963753851405e-06
    stance_foot_height_m: 3.1042670405045936e-07
    rod_closure_m: 1.087833156887541e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.975545894281892e-06
    average_torso_yaw_rad: 2.517915018875722e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.4369012721433277e-11
    touchdown_foot_height_m: 1.6012330350534398e-12
    impact_velocity_xy_mps: 1.4723333663368976e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.133671265866724e-13
  worst_violation: 7.975545894281892e-06
  forward_simulation:
    pelvis_deviation_m: 9.35625992123109e-06
    swing_foot_deviation_m: 5.389578877228689e-05
    forward_sim_deviation_m: 5.389578877228689e-05
    integrator_steps: 100
  forward_sim_deviation_m: 5.389578877228689e-05
  periodicity_residual: 2.2560579071573272e-08
  dynamics_residual_N: 0.291986849826646
  pair:
    periodicity_a_to_b: 1.695125850798007e-08
    periodicity_b_to_a: 2.2560579071573272e-08
    average_sagittal_velocity_mps: 0.20000000000000004
    average_lateral_velocity_mps: 0.10000000000000055
    average_sagittal_velocity_error_mps: 2.7755575615628914e-17
    average_lateral_velocity_error_mps: 5.412337245047638e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_m0_10
step_cost:
  total: 3766.0647135550803
  torque: 3700.5367327547187
  posture: 65.52798080036159
problem_key: 0e0de8444d939eed
