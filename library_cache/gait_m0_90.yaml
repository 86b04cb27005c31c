problem:
  speed_mps: -0.9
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
iterations: 710
solve_time_s: 237.6128783889999
dynamics_time_s: 127.76042523543583
cost:
  total: 4084.647965962651
  torque: 3946.7130236387834
  posture: 137.93494232386797
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.3378306447292543e-05
    stance_foot_height_m: 3.182077902529057e-06
    rod_closure_m: 3.8030343318951054e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.00017871483063161553
    pelvis_stance_distance_m: 1.0047161103088342e-08
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.8116505349379843e-08
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.95167520988205e-11
    touchdown_foot_height_m: 4.8502757366009064e-11
    impact_velocity_xy_mps: 1.6687567588288903e-09
    impact_velocity_z_mps: 9.925689825607265e-09
    average_sagittal_velocity_mps: 5.417888360170764e-14
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.8528880652013413e-09
  worst_violation: 0.00017871483063161553
  forward_simulation:
    pelvis_deviation_m: 0.0003264963346745022
    swing_foot_deviation_m: 0.0031513014003659206
    forward_sim_deviation_m: 0.0031513014003659206
    integrator_steps: 206
  forward_sim_deviation_m: 0.0031513014003659206
  periodicity_residual: 1.7770290516860854e-09
problem_key: 4319968a42c5ba28
