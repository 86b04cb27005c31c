problem:
  speed_mps: 0.8
  lateral_speed_mps: -0.1
  step_height_m: -0.1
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
iterations: 12
solve_time_s: 3.0541031999964616
dynamics_time_s: 0.7487783750111703
cost:
  total: 4607.1119831768665
  torque: 4464.329764477172
  posture: 142.78221869969482
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.407969199562764e-07
    stance_foot_height_m: 1.1174884866071988e-07
    rod_closure_m: 9.740541706548811e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.493826422818597e-07
    average_torso_yaw_rad: 4.0682300018546683e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.93366525286416e-11
    touchdown_foot_height_m: 5.860173457605811e-12
    impact_velocity_xy_mps: 2.11969330976558e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.4075854077618715e-13
  worst_violation: 4.0682300018546683e-07
  forward_simulation:
    pelvis_deviation_m: 3.3926896359604866e-07
    swing_foot_deviation_m: 1.6560380817467899e-06
    forward_sim_deviation_m: 1.6560380817467899e-06
    integrator_steps: 105
  forward_sim_deviation_m: 1.6560380817467899e-06
  periodicity_residual: 4.677722653667615e-09
  dynamics_residual_N: 0.11866379753931788
  pair:
    periodicity_a_to_b: 4.677722653667615e-09
    periodicity_b_to_a: 4.6762116401311005e-09
    average_sagittal_velocity_mps: 0.7999999999999999
    average_lateral_velocity_mps: -0.09999999999999946
    average_sagittal_velocity_error_mps: 1.1102230246251565e-16
    average_lateral_velocity_error_mps: 5.412337245047638e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_80_vy_p0_10_h_m0_10
step_cost:
  total: 4636.607479111801
  torque: 4491.249027913448
  posture: 145.35845119835275
problem_key: 94ab10cef575ba06
