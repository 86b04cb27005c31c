problem:
  speed_mps: -0.7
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
iterations: 907
solve_time_s: 320.5470189759999
dynamics_time_s: 170.5060568031804
cost:
  total: 3822.417333250361
  torque: 3705.03025518078
  posture: 117.38707806958092
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.224204981611134e-06
    stance_foot_height_m: 7.911791526649115e-07
    rod_closure_m: 1.1665599597421306e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 9.837873420376342e-05
    pelvis_stance_distance_m: 8.725648648066908e-09
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.4290950857594187e-08
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 3.0636573002417797e-10
    touchdown_foot_height_m: 1.93674447312997e-09
    impact_velocity_xy_mps: 9.430197664702058e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 5.1736392947532295e-14
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 6.722495893285441e-10
  worst_violation: 9.837873420376342e-05
  forward_simulation:
    pelvis_deviation_m: 6.390193393884438e-05
    swing_foot_deviation_m: 0.0003385288053453848
    forward_sim_deviation_m: 0.0003385288053453848
    integrator_steps: 199
  forward_sim_deviation_m: 0.0003385288053453848
  periodicity_residual: 6.385386830398687e-09
problem_key: b0bad43f04b3edaa
