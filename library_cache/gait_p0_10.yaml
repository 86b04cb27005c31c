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
    objective_scale: 0.1
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 587
solve_time_s: 296.282350614998
dynamics_time_s: 157.7043687690384
cost:
  total: 3547.8681034922915
  torque: 3472.2199653078915
  posture: 75.64813818439991
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7589271280454843e-06
    stance_foot_height_m: 7.004929512902103e-07
    rod_closure_m: 5.272106085030259e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 6.220384489552533e-06
    pelvis_stance_distance_m: 4.6570037515181184e-07
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 2.6433395245097863e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.653294979313885e-09
    touchdown_foot_height_m: 3.6857962515401965e-10
    impact_velocity_xy_mps: 4.401275760512746e-09
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.2540524174653456e-12
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 4.348414961441449e-10
  worst_violation: 6.220384489552533e-06
  forward_simulation:
    pelvis_deviation_m: 5.179028136608726e-05
    swing_foot_deviation_m: 0.0003967863165052899
    forward_sim_deviation_m: 0.0003967863165052899
    integrator_steps: 202
  forward_sim_deviation_m: 0.0003967863165052899
  periodicity_residual: 4.9575164251525194e-09
problem_key: 26eb07248c91e7c6
