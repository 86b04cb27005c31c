problem:
  speed_mps: 0.8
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
iterations: 1174
solve_time_s: 391.69331606099877
dynamics_time_s: 207.49176816184445
cost:
  total: 4085.1971403979524
  torque: 3951.9237156385957
  posture: 133.27342475935646
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7027180862785873e-05
    stance_foot_height_m: 4.6065626556276995e-06
    rod_closure_m: 4.68015248777931e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 4.8341032834992026e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 5.268548315445678e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8651525309267447e-11
    touchdown_foot_height_m: 2.0844229120520197e-12
    impact_velocity_xy_mps: 1.3486117669651854e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.220446049250313e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 4.9968917892329046e-12
  worst_violation: 4.8341032834992026e-05
  forward_simulation:
    pelvis_deviation_m: 0.0004111763357886604
    swing_foot_deviation_m: 0.0022031654942333122
    forward_sim_deviation_m: 0.0022031654942333122
    integrator_steps: 215
  forward_sim_deviation_m: 0.0022031654942333122
  periodicity_residual: 1.0128431426892348e-10
problem_key: 39d195bcaaee0b1a
