problem:
  speed_mps: -1.0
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
iterations: 2140
solve_time_s: 752.2048027889996
dynamics_time_s: 405.4578647476901
cost:
  total: 4221.504114508213
  torque: 4080.5329494251905
  posture: 140.9711650830225
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2828781730339633e-05
    stance_foot_height_m: 3.4679878125123964e-06
    rod_closure_m: 4.6094368322258106e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0001243962994852965
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 4.469945032886148e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.6878569155913296e-10
    touchdown_foot_height_m: 5.3082815920646453e-11
    impact_velocity_xy_mps: 2.0405249747205894e-09
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.4860535852155863e-10
  worst_violation: 0.0001243962994852965
  forward_simulation:
    pelvis_deviation_m: 0.0003336363512362885
    swing_foot_deviation_m: 0.0030628702103093625
    forward_sim_deviation_m: 0.0030628702103093625
    integrator_steps: 203
  forward_sim_deviation_m: 0.0030628702103093625
  periodicity_residual: 8.108368948489542e-09
problem_key: 7848d8e89f779d56
