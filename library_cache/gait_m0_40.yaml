problem:
  speed_mps: -0.4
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
    objective_scale: 0.1
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 156
solve_time_s: 55.05627639999875
dynamics_time_s: 31.224249494342075
cost:
  total: 3607.152692254397
  torque: 3506.583175793367
  posture: 100.56951646103015
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.713950881700239e-07
    stance_foot_height_m: 4.1212239168531006e-07
    rod_closure_m: 1.7742129987396993e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 5.317818545819142e-06
    pelvis_stance_distance_m: 6.629205606678568e-08
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 2.0806995247417415e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.0041199821032812e-08
    touchdown_foot_height_m: 2.822824238246646e-09
    impact_velocity_xy_mps: 9.48347289586593e-10
    impact_velocity_z_mps: 9.854302929213077e-09
    average_sagittal_velocity_mps: 1.668609694860379e-12
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 4.088061000828702e-10
  worst_violation: 5.317818545819142e-06
  forward_simulation:
    pelvis_deviation_m: 1.6970874268673257e-06
    swing_foot_deviation_m: 5.9014318319175975e-06
    forward_sim_deviation_m: 5.9014318319175975e-06
    integrator_steps: 158
  forward_sim_deviation_m: 5.9014318319175975e-06
  periodicity_residual: 1.0945591655264764e-08
problem_key: c1187a4697b8087a
