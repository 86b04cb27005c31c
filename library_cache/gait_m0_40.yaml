problem:
  speed_mps: -0.4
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
iterations: 484
solve_time_s: 236.26110081799925
dynamics_time_s: 125.23194969688666
cost:
  total: 3661.2004773512863
  torque: 3559.528415427997
  posture: 101.6720619232894
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.582140669395773e-06
    stance_foot_height_m: 1.5098890365078388e-06
    rod_closure_m: 1.8349010089124818e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 2.7099361183946513e-06
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.4841361539036368e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.9574352406557798e-10
    touchdown_foot_height_m: 7.539369822895381e-11
    impact_velocity_xy_mps: 1.757259775711689e-09
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1657341758564144e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.5717628027166484e-10
  worst_violation: 4.582140669395773e-06
  forward_simulation:
    pelvis_deviation_m: 9.790750658892628e-05
    swing_foot_deviation_m: 0.0004384345425682599
    forward_sim_deviation_m: 0.0004384345425682599
    integrator_steps: 200
  forward_sim_deviation_m: 0.0004384345425682599
  periodicity_residual: 3.280823113183118e-09
problem_key: 49d3cd2e6488ced0
