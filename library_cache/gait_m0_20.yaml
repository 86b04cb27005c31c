problem:
  speed_mps: -0.2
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
iterations: 145
solve_time_s: 46.532115001999045
dynamics_time_s: 22.326096428711026
cost:
  total: 3552.8391083468027
  torque: 3466.474024291438
  posture: 86.36508405536445
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7648571300765692e-06
    stance_foot_height_m: 4.2182021192660457e-07
    rod_closure_m: 2.1665225169442692e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 1.821297367032848e-06
    pelvis_stance_distance_m: 3.37379769010937e-07
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 5.742129329314172e-08
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.1815069710197622e-10
    touchdown_foot_height_m: 1.983281594508668e-11
    impact_velocity_xy_mps: 2.3159070217104727e-09
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.6339707364920741e-13
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.1341972633592832e-10
  worst_violation: 1.821297367032848e-06
  forward_simulation:
    pelvis_deviation_m: 6.58627432095376e-06
    swing_foot_deviation_m: 4.0022356916369544e-05
    forward_sim_deviation_m: 4.0022356916369544e-05
    integrator_steps: 168
  forward_sim_deviation_m: 4.0022356916369544e-05
  periodicity_residual: 2.339774041182352e-09
problem_key: 2bc58690cb00a1d6
