problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.3
  step_height_m: 0.0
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
iterations: 14
solve_time_s: 5.19285459099774
dynamics_time_s: 1.315281615970889
cost:
  total: 3997.8272040679954
  torque: 3892.821831524638
  posture: 105.00537254335711
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.889493236490353e-08
    stance_foot_height_m: 4.937617555100804e-08
    rod_closure_m: 2.6248003770490413e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 6.863306876457001e-08
    average_torso_yaw_rad: 3.0879319522155195e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.437192582246139e-13
    touchdown_foot_height_m: 5.296665883669505e-13
    impact_velocity_xy_mps: 1.2473480581753904e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.552713678800501e-15
  worst_violation: 3.0879319522155195e-07
  forward_simulation:
    pelvis_deviation_m: 5.878416713802213e-08
    swing_foot_deviation_m: 1.603225335021019e-06
    forward_sim_deviation_m: 1.603225335021019e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.603225335021019e-06
  periodicity_residual: 4.138754561289204e-09
  dynamics_residual_N: 0.02049532776339902
  pair:
    periodicity_a_to_b: 3.910089918512938e-09
    periodicity_b_to_a: 4.138754561289204e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.2999999999999999
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.1102230246251565e-16
initial_guess: warm-primal-dual
partner: gait_p0_00_vy_m0_30
step_cost:
  total: 4000.10749181874
  torque: 3895.291827058759
  posture: 104.81566475998112
problem_key: 52ad82325e7c9dfa
