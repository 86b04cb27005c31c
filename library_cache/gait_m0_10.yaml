problem:
  speed_mps: -0.1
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
iterations: 108
solve_time_s: 58.565274386000965
dynamics_time_s: 27.778314275896264
cost:
  total: 3534.427753863392
  torque: 3459.396025745219
  posture: 75.03172811817274
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.005932563387992e-06
    stance_foot_height_m: 8.452137732276044e-07
    rod_closure_m: 3.9638914373085754e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 5.033473613469397e-07
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.8151482957835937e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.069869676174779e-08
    touchdown_foot_height_m: 4.853371336765999e-09
    impact_velocity_xy_mps: 2.470671514598344e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 4.7557902060901824e-11
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.1863400806741993e-13
  worst_violation: 3.005932563387992e-06
  forward_simulation:
    pelvis_deviation_m: 1.7944721540467873e-05
    swing_foot_deviation_m: 0.0001708403255852485
    forward_sim_deviation_m: 0.0001708403255852485
    integrator_steps: 194
  forward_sim_deviation_m: 0.0001708403255852485
  periodicity_residual: 8.030272843906339e-08
problem_key: 544058d65e1af2c4
