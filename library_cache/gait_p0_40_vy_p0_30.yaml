problem:
  speed_mps: 0.4
  lateral_speed_mps: 0.3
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
iterations: 12
solve_time_s: 6.546311234000314
dynamics_time_s: 2.242412451952987
cost:
  total: 3928.4708835666443
  torque: 3829.531957841741
  posture: 98.93892572490321
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.151929794109609e-06
    stance_foot_height_m: 4.1396882551753e-07
    rod_closure_m: 1.1289269519210166e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.010146572584708e-06
    average_torso_yaw_rad: 3.2400738773398496e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.7956787943240544e-11
    touchdown_foot_height_m: 4.877306891692967e-12
    impact_velocity_xy_mps: 8.650151428479802e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 6.766587290485404e-12
  worst_violation: 7.010146572584708e-06
  forward_simulation:
    pelvis_deviation_m: 6.001175335964879e-06
    swing_foot_deviation_m: 3.887719282273012e-05
    forward_sim_deviation_m: 3.887719282273012e-05
    integrator_steps: 100
  forward_sim_deviation_m: 3.887719282273012e-05
  periodicity_residual: 4.905415518230427e-08
  dynamics_residual_N: 0.3356244094543044
  pair:
    periodicity_a_to_b: 1.7818539088665375e-08
    periodicity_b_to_a: 4.905415518230427e-08
    average_sagittal_velocity_mps: 0.40000000000000047
    average_lateral_velocity_mps: 0.29999999999999916
    average_sagittal_velocity_error_mps: 4.440892098500626e-16
    average_lateral_velocity_error_mps: 8.326672684688674e-16
initial_guess: warm-primal-dual
partner: gait_p0_40_vy_m0_30
step_cost:
  total: 3943.612018860988
  torque: 3845.4514966589854
  posture: 98.16052220200272
problem_key: 6fb8c339a54a17a2
