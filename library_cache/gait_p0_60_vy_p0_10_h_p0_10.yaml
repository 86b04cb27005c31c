problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.1
  step_height_m: 0.1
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
iterations: 13
solve_time_s: 3.312506733003829
dynamics_time_s: 0.7856853969569784
cost:
  total: 4721.872516309941
  torque: 4577.3854954977705
  posture: 144.48702081217084
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.8367507917393944e-07
    stance_foot_height_m: 1.0656631792976823e-07
    rod_closure_m: 1.6327128538051738e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.9973774024373203e-07
    average_torso_yaw_rad: 4.552640080353852e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.7205786590570256e-12
    touchdown_foot_height_m: 4.4325654258159375e-13
    impact_velocity_xy_mps: 1.6267961804039555e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.659739592076221e-15
  worst_violation: 4.552640080353852e-07
  forward_simulation:
    pelvis_deviation_m: 6.402238431521925e-07
    swing_foot_deviation_m: 9.879392273182868e-06
    forward_sim_deviation_m: 9.879392273182868e-06
    integrator_steps: 105
  forward_sim_deviation_m: 9.879392273182868e-06
  periodicity_residual: 3.756182920255924e-09
  dynamics_residual_N: 0.1177960906444806
  pair:
    periodicity_a_to_b: 3.756182920255924e-09
    periodicity_b_to_a: 3.5729676994833426e-09
    average_sagittal_velocity_mps: 0.6
    average_lateral_velocity_mps: 0.10000000000000016
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.5265566588595902e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_m0_10_h_p0_10
step_cost:
  total: 4730.088676015387
  torque: 4587.921304778816
  posture: 142.1673712365709
problem_key: 4196129ddf4a802e
