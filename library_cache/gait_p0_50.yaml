problem:
  speed_mps: 0.5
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
iterations: 161
solve_time_s: 56.10784931100352
dynamics_time_s: 28.13108715031194
cost:
  total: 3609.9355146131497
  torque: 3492.919145622769
  posture: 117.01636899038057
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.7454383684233363e-06
    stance_foot_height_m: 1.207438444617015e-06
    rod_closure_m: 2.574980229042012e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 1.7841292980463885e-05
    pelvis_stance_distance_m: 8.395279627038121e-07
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 3.3374055751411377e-07
    swing_clearance_m: 4.6884998938789835e-09
    touchdown_foot_pitch_rad: 7.56773360961876e-11
    touchdown_foot_height_m: 1.4417786409204325e-11
    impact_velocity_xy_mps: 1.1579556870918564e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1934897514720433e-14
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 9.596323735650003e-12
  worst_violation: 1.7841292980463885e-05
  forward_simulation:
    pelvis_deviation_m: 3.209351016118176e-05
    swing_foot_deviation_m: 7.60482210385806e-05
    forward_sim_deviation_m: 7.60482210385806e-05
    integrator_steps: 182
  forward_sim_deviation_m: 7.60482210385806e-05
  periodicity_residual: 1.301985186330512e-10
problem_key: 572085a87534947a
