problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.3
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
iterations: 10
solve_time_s: 3.784116611997888
dynamics_time_s: 0.8669223020333447
cost:
  total: 4839.936073900371
  torque: 4723.9057555601485
  posture: 116.03031834022289
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.122301256574538e-08
    stance_foot_height_m: 6.986391830332561e-08
    rod_closure_m: 9.98842120125687e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 3.310811066485333e-08
    average_torso_yaw_rad: 4.1170200127424277e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.99600263962991e-10
    touchdown_foot_height_m: 2.006636523610439e-11
    impact_velocity_xy_mps: 2.689964917479415e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.326850072151501e-13
  worst_violation: 4.1170200127424277e-07
  forward_simulation:
    pelvis_deviation_m: 1.5301220584827078e-07
    swing_foot_deviation_m: 3.135957785866532e-06
    forward_sim_deviation_m: 3.135957785866532e-06
    integrator_steps: 113
  forward_sim_deviation_m: 3.135957785866532e-06
  periodicity_residual: 4.433891809263457e-09
  dynamics_residual_N: 0.08442330731236325
  pair:
    periodicity_a_to_b: 3.757268496329402e-09
    periodicity_b_to_a: 4.433891809263457e-09
    average_sagittal_velocity_mps: 0.20000000000000018
    average_lateral_velocity_mps: -0.3
    average_sagittal_velocity_error_mps: 1.6653345369377348e-16
    average_lateral_velocity_error_mps: 0.0
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_30_h_p0_10
step_cost:
  total: 4671.047886920726
  torque: 4557.740274116686
  posture: 113.30761280403998
problem_key: 51af55b2cbdabbcf
