problem:
  speed_mps: 0.3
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
iterations: 803
solve_time_s: 287.098138940999
dynamics_time_s: 153.9675142352571
cost:
  total: 3724.405338031259
  torque: 3632.130610179753
  posture: 92.27472785150567
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.6279812381107e-06
    stance_foot_height_m: 1.2177192902848577e-06
    rod_closure_m: 4.163218769726029e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 5.475631169465922e-05
    pelvis_stance_distance_m: 9.812591184044095e-09
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.8788328116556546e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.767191393230618e-11
    touchdown_foot_height_m: 1.6278161457661255e-10
    impact_velocity_xy_mps: 2.692169139664411e-10
    impact_velocity_z_mps: 9.825118496564755e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.101585654974315e-10
  worst_violation: 5.475631169465922e-05
  forward_simulation:
    pelvis_deviation_m: 0.00021905407483462837
    swing_foot_deviation_m: 0.0007884640018016883
    forward_sim_deviation_m: 0.0007884640018016883
    integrator_steps: 191
  forward_sim_deviation_m: 0.0007884640018016883
  periodicity_residual: 1.2589965181497575e-09
problem_key: e239f4470dc7e964
