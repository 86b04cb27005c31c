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
    objective_scale: 0.1
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 233
solve_time_s: 82.9298812119996
dynamics_time_s: 39.33714136304843
cost:
  total: 3709.7257883476814
  torque: 3581.500790972147
  posture: 128.2249973755343
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 5.572025636349509e-06
    stance_foot_height_m: 1.3035408324840736e-06
    rod_closure_m: 2.9152402714061054e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 9.868616543173836e-06
    pelvis_stance_distance_m: 4.630308469977251e-08
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 3.587838240674997e-07
    swing_clearance_m: 8.33279797940456e-09
    touchdown_foot_pitch_rad: 1.2151350479847184e-12
    touchdown_foot_height_m: 6.580638811648498e-13
    impact_velocity_xy_mps: 7.882805519443536e-12
    impact_velocity_z_mps: 9.065358463899997e-09
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 4.879563419990518e-11
  worst_violation: 9.868616543173836e-06
  forward_simulation:
    pelvis_deviation_m: 1.53428156105978e-05
    swing_foot_deviation_m: 0.00019509553188116734
    forward_sim_deviation_m: 0.00019509553188116734
    integrator_steps: 183
  forward_sim_deviation_m: 0.00019509553188116734
  periodicity_residual: 5.894129628813971e-11
problem_key: 8b5d0a9481a1414b
