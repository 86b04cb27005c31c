problem:
  speed_mps: 0.1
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
iterations: 62
solve_time_s: 23.20266062399969
dynamics_time_s: 12.19070198375266
cost:
  total: 4518.896245841404
  torque: 4368.728113518871
  posture: 150.16813232253304
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0460348929028362e-05
    stance_foot_height_m: 6.775521585018762e-06
    rod_closure_m: 1.1831382540350432e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 9.80750630708016e-09
    pelvis_stance_distance_m: 1.528538807749058e-06
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 9.239311660235242e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 8.154483148588074e-10
    touchdown_foot_height_m: 7.418844011342074e-11
    impact_velocity_xy_mps: 5.5481084839296596e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 5.938444180841884e-13
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 5.645315326319178e-10
  worst_violation: 1.0460348929028362e-05
  forward_simulation:
    pelvis_deviation_m: 0.00013990348266732907
    swing_foot_deviation_m: 0.0004704774169375794
    forward_sim_deviation_m: 0.0004704774169375794
    integrator_steps: 204
  forward_sim_deviation_m: 0.0004704774169375794
  periodicity_residual: 4.835756572951766e-09
problem_key: c8ea57640aa46cad
