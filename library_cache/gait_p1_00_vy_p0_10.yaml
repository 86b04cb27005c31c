problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.1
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
iterations: 11
solve_time_s: 2.6190563779964577
dynamics_time_s: 0.6210956330323825
cost:
  total: 4190.89870900405
  torque: 4050.4139630966183
  posture: 140.4847459074312
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7023676347066585e-07
    stance_foot_height_m: 1.7023717346215106e-07
    rod_closure_m: 6.887013181966495e-11
    friction_cone_N: 4.415606210909051e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.905427236218007e-07
    average_torso_yaw_rad: 5.795090514404411e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.079968419725928e-11
    touchdown_foot_height_m: 2.15858581009698e-12
    impact_velocity_xy_mps: 1.7070610902484087e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 5.1736392947532295e-14
  worst_violation: 5.795090514404411e-07
  forward_simulation:
    pelvis_deviation_m: 6.289318162143401e-07
    swing_foot_deviation_m: 8.878598679451156e-06
    forward_sim_deviation_m: 8.878598679451156e-06
    integrator_steps: 95
  forward_sim_deviation_m: 8.878598679451156e-06
  periodicity_residual: 4.428625466346148e-09
  dynamics_residual_N: 0.16533353181526422
  pair:
    periodicity_a_to_b: 4.428625466346148e-09
    periodicity_b_to_a: 4.403744924275088e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: 0.10000000000000002
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_m0_10
step_cost:
  total: 4201.9484219080405
  torque: 4062.4844104422077
  posture: 139.46401146583295
problem_key: 7d42e27f8df358b7
