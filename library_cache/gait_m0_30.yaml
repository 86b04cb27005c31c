problem:
  speed_mps: -0.3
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
iterations: 1458
solve_time_s: 736.0831635229988
dynamics_time_s: 384.08332169654204
cost:
  total: 3626.573474635403
  torque: 3530.296473395898
  posture: 96.27700123950484
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 5.826378597514892e-06
    stance_foot_height_m: 1.772305480145231e-06
    rod_closure_m: 1.9671594353454225e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 4.989487450479668e-06
    pelvis_stance_distance_m: 2.575989666464551e-06
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.4718648080988984e-07
    swing_clearance_m: 9.152234164977457e-09
    touchdown_foot_pitch_rad: 9.9566756668282e-11
    touchdown_foot_height_m: 4.2045845971561135e-11
    impact_velocity_xy_mps: 4.581163601247162e-09
    impact_velocity_z_mps: 8.392698092052342e-09
    average_sagittal_velocity_mps: 1.224020884649235e-13
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.5799785358392455e-10
  worst_violation: 5.826378597514892e-06
  forward_simulation:
    pelvis_deviation_m: 0.00010970723742471598
    swing_foot_deviation_m: 0.0005784507937171326
    forward_sim_deviation_m: 0.0005784507937171326
    integrator_steps: 206
  forward_sim_deviation_m: 0.0005784507937171326
  periodicity_residual: 3.2800340776795167e-09
problem_key: 259b541401e8bd95
