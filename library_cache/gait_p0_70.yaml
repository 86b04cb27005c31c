problem:
  speed_mps: 0.7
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
iterations: 257
solve_time_s: 81.77529777199925
dynamics_time_s: 42.1164317279181
cost:
  total: 4170.838178052214
  torque: 4030.7094738825845
  posture: 140.12870416962934
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.559300070592574e-05
    stance_foot_height_m: 6.923797083842331e-06
    rod_closure_m: 6.372006700061661e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 3.416927706717532e-05
    pelvis_stance_distance_m: 9.994993055428836e-09
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.3000872508823862e-06
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.2918576795086881e-09
    touchdown_foot_height_m: 1.4422121830115486e-10
    impact_velocity_xy_mps: 2.4989447616556865e-10
    impact_velocity_z_mps: 9.855395166624703e-09
    average_sagittal_velocity_mps: 2.2534196730816802e-12
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 8.688783026400415e-11
  worst_violation: 3.416927706717532e-05
  forward_simulation:
    pelvis_deviation_m: 0.0005660678655742679
    swing_foot_deviation_m: 0.002067473537104997
    forward_sim_deviation_m: 0.002067473537104997
    integrator_steps: 193
  forward_sim_deviation_m: 0.002067473537104997
  periodicity_residual: 1.6972277361304577e-08
problem_key: 6717fa38c1147071
