problem:
  speed_mps: -0.5
  step_time_s: 0.4
  num_knots: 16
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  stance_width_m: 0.27
  solver:
    name: ipopt
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 738
solve_time_s: 268.1392548570002
dynamics_time_s: 138.54994327826535
cost:
  total: 3890.970439248471
  torque: 3768.8120647380215
  posture: 122.15837451044945
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5398982225564573e-05
    stance_foot_height_m: 3.766686123458929e-06
    rod_closure_m: 5.145735060274603e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 3.181770881749424e-05
    pelvis_stance_distance_m: 2.816109699654845e-06
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 5.088433558617924e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.104180259925524e-07
    touchdown_foot_height_m: 9.893936302185491e-09
    impact_velocity_xy_mps: 1.7799401952345306e-09
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.2656542480726785e-14
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.6610135489258937e-10
  worst_violation: 3.181770881749424e-05
  forward_simulation:
    pelvis_deviation_m: 0.0003696645261589219
    swing_foot_deviation_m: 0.0016685384734076007
    forward_sim_deviation_m: 0.0016685384734076007
    integrator_steps: 211
  forward_sim_deviation_m: 0.0016685384734076007
  periodicity_residual: 4.1165588715585955e-09
problem_key: bfa6cfc20c3e78d0
