problem:
  speed_mps: -0.8
  lateral_speed_mps: 0.0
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
iterations: 11
solve_time_s: 2.4163687549953465
dynamics_time_s: 0.7041574000249966
cost:
  total: 4750.455216573595
  torque: 4621.19185240239
  posture: 129.26336417120444
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.228065278303548e-06
    stance_foot_height_m: 2.1855677682161567e-06
    rod_closure_m: 3.9204117729951804e-10
    friction_cone_N: 6.493364926926287e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.449360955559706e-05
    average_torso_yaw_rad: 4.830713725562097e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.0683935452584335e-10
    touchdown_foot_height_m: 1.9516693816612474e-11
    impact_velocity_xy_mps: 2.304378909911975e-12
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    unit_quaternion: 1.7497114868092467e-13
  worst_violation: 1.449360955559706e-05
  forward_simulation:
    pelvis_deviation_m: 2.2629145461558312e-05
    swing_foot_deviation_m: 0.00026380928395938204
    forward_sim_deviation_m: 0.00026380928395938204
    integrator_steps: 103
  forward_sim_deviation_m: 0.00026380928395938204
  periodicity_residual: 6.169628097296709e-08
  dynamics_residual_N: 0.44973847286726
initial_guess: warm-primal-dual
problem_key: 523d86d549c6bc7c
