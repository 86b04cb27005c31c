problem:
  speed_mps: -1.0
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
iterations: 243
solve_time_s: 94.76234424100039
dynamics_time_s: 45.19882972406049
cost:
  total: 3945.3355818283285
  torque: 3817.3427675267753
  posture: 127.99281430155295
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.02490114854992e-06
    stance_foot_height_m: 2.393901530575726e-06
    rod_closure_m: 7.079494768191807e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 8.139683903365946e-05
    pelvis_stance_distance_m: 9.984252979933217e-09
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 2.4951412439661036e-07
    swing_clearance_m: 9.388928773335081e-09
    touchdown_foot_pitch_rad: 4.82318263668701e-12
    touchdown_foot_height_m: 2.0179323489966094e-11
    impact_velocity_xy_mps: 6.1872640344518e-10
    impact_velocity_z_mps: 9.337166595457802e-09
    average_sagittal_velocity_mps: 5.551115123125783e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 5.273936842797866e-11
  worst_violation: 8.139683903365946e-05
  forward_simulation:
    pelvis_deviation_m: 3.156508043336599e-05
    swing_foot_deviation_m: 0.0003639314122571623
    forward_sim_deviation_m: 0.0003639314122571623
    integrator_steps: 195
  forward_sim_deviation_m: 0.0003639314122571623
  periodicity_residual: 3.915194862758042e-09
problem_key: 0464916d3bdc09e5
