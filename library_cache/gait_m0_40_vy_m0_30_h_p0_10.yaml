problem:
  speed_mps: -0.4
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
iterations: 18
solve_time_s: 8.547407163998287
dynamics_time_s: 2.13845558900357
cost:
  total: 4721.995936400421
  torque: 4609.914719678224
  posture: 112.08121672219686
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1513358919024164e-07
    stance_foot_height_m: 1.0335193254690234e-07
    rod_closure_m: 1.1766176921668148e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.842999760056713e-07
    average_torso_yaw_rad: 3.2374966659246517e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.9180244123192002e-10
    touchdown_foot_height_m: 1.6927168000613335e-11
    impact_velocity_xy_mps: 1.0758841734181956e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 3.248512570053208e-13
  worst_violation: 3.2374966659246517e-07
  forward_simulation:
    pelvis_deviation_m: 2.640115369077571e-07
    swing_foot_deviation_m: 1.9415660850949853e-06
    forward_sim_deviation_m: 1.9415660850949853e-06
    integrator_steps: 108
  forward_sim_deviation_m: 1.9415660850949853e-06
  periodicity_residual: 3.804249359973255e-09
  dynamics_residual_N: 0.08160385727182984
  pair:
    periodicity_a_to_b: 3.804249359973255e-09
    periodicity_b_to_a: 3.774410339829615e-09
    average_sagittal_velocity_mps: -0.40000000000000124
    average_lateral_velocity_mps: -0.2999999999999998
    average_sagittal_velocity_error_mps: 1.2212453270876722e-15
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_30_h_p0_10
step_cost:
  total: 4594.287831858688
  torque: 4485.571366793767
  posture: 108.71646506492078
problem_key: d64e7efcd3c1f6ec
