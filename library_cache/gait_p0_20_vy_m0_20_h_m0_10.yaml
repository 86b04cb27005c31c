problem:
  speed_mps: 0.2
  lateral_speed_mps: -0.2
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
iterations: 11
solve_time_s: 2.7670926810023957
dynamics_time_s: 0.648451255990949
cost:
  total: 4449.388626629969
  torque: 4363.977940686136
  posture: 85.41068594383262
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.078121075193117e-07
    stance_foot_height_m: 7.64765865288175e-08
    rod_closure_m: 6.560285648049557e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 5.5461508952597306e-08
    average_torso_yaw_rad: 2.268133954177326e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.5008302115973266e-10
    touchdown_foot_height_m: 3.086675359753599e-11
    impact_velocity_xy_mps: 1.0749920918706746e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.780797731498751e-13
  worst_violation: 2.268133954177326e-07
  forward_simulation:
    pelvis_deviation_m: 1.7327563529889982e-07
    swing_foot_deviation_m: 9.319704608358421e-07
    forward_sim_deviation_m: 9.319704608358421e-07
    integrator_steps: 111
  forward_sim_deviation_m: 9.319704608358421e-07
  periodicity_residual: 4.330270364505395e-09
  dynamics_residual_N: 0.052861845726519974
  pair:
    periodicity_a_to_b: 4.330270364505395e-09
    periodicity_b_to_a: 4.2131241273501985e-09
    average_sagittal_velocity_mps: 0.20000000000000018
    average_lateral_velocity_mps: -0.20000000000000004
    average_sagittal_velocity_error_mps: 1.6653345369377348e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p0_20_vy_p0_20_h_m0_10
step_cost:
  total: 4532.154201759223
  torque: 4445.552529679111
  posture: 86.60167208011134
problem_key: 43bcfe35515aea08
