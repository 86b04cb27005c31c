problem:
  speed_mps: 0.4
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
iterations: 1911
solve_time_s: 702.1647869049993
dynamics_time_s: 371.4134460033056
cost:
  total: 3741.053055012475
  torque: 3642.3595324488374
  posture: 98.69352256363736
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.5518822913693793e-06
    stance_foot_height_m: 1.4070463881243889e-06
    rod_closure_m: 3.0899124370264985e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 8.301123166387647e-05
    pelvis_stance_distance_m: 5.535090591868297e-06
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 3.135946524809516e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.8243655600596407e-11
    touchdown_foot_height_m: 4.104036555041546e-12
    impact_velocity_xy_mps: 9.155653318826396e-11
    impact_velocity_z_mps: 9.882249241144336e-09
    average_sagittal_velocity_mps: 5.551115123125783e-17
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.8063328610651297e-12
  worst_violation: 8.301123166387647e-05
  forward_simulation:
    pelvis_deviation_m: 0.00014562808063891224
    swing_foot_deviation_m: 0.0006407410629661218
    forward_sim_deviation_m: 0.0006407410629661218
    integrator_steps: 207
  forward_sim_deviation_m: 0.0006407410629661218
  periodicity_residual: 1.1755552087322485e-10
problem_key: da680eeeca9756ce
