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
    objective_scale: 0.1
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 273
solve_time_s: 81.95208599299804
dynamics_time_s: 42.798029741479695
cost:
  total: 3606.1391116463456
  torque: 3485.438128121153
  posture: 120.70098352519229
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.3015636847201204e-06
    stance_foot_height_m: 7.084594959988477e-07
    rod_closure_m: 2.4364044115543493e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 2.948835686744644e-08
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 3.343102645734196e-07
    swing_clearance_m: 6.847132777432208e-09
    touchdown_foot_pitch_rad: 5.22422534165067e-11
    touchdown_foot_height_m: 5.129852792551404e-11
    impact_velocity_xy_mps: 4.208400121208834e-09
    impact_velocity_z_mps: 9.416647239746112e-09
    average_sagittal_velocity_mps: 5.551115123125783e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.642806056802783e-10
  worst_violation: 2.3015636847201204e-06
  forward_simulation:
    pelvis_deviation_m: 1.7638430219308024e-05
    swing_foot_deviation_m: 0.00020545038069485626
    forward_sim_deviation_m: 0.00020545038069485626
    integrator_steps: 169
  forward_sim_deviation_m: 0.00020545038069485626
  periodicity_residual: 2.060499659783943e-08
problem_key: 418122dfe502ff3e
