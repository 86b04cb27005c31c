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
    objective_scale: 0.1
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 216
solve_time_s: 79.47871144100282
dynamics_time_s: 43.6426785560252
cost:
  total: 3567.043395955704
  torque: 3470.3796387060424
  posture: 96.66375724966177
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.1598771418884777e-06
    stance_foot_height_m: 3.377409800928155e-07
    rod_closure_m: 1.8746659780077835e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 3.5279530148646376e-06
    pelvis_stance_distance_m: 1.1461091853348648e-07
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.0726501355814034e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.300471267749707e-10
    touchdown_foot_height_m: 5.185526313900013e-11
    impact_velocity_xy_mps: 1.2975251929596523e-09
    impact_velocity_z_mps: 4.588635027502619e-09
    average_sagittal_velocity_mps: 1.8707257964933888e-14
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.215033740287197e-09
  worst_violation: 3.5279530148646376e-06
  forward_simulation:
    pelvis_deviation_m: 2.6179755440579514e-06
    swing_foot_deviation_m: 2.2961497475429282e-05
    forward_sim_deviation_m: 2.2961497475429282e-05
    integrator_steps: 167
  forward_sim_deviation_m: 2.2961497475429282e-05
  periodicity_residual: 1.0823293372652643e-09
problem_key: f53d47ce24ac40da
