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
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 493
solve_time_s: 249.96181534399875
dynamics_time_s: 125.66428354214986
cost:
  total: 3536.462602012832
  torque: 3450.1728550916873
  posture: 86.28974692114481
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.144672204413723e-06
    stance_foot_height_m: 8.72063249772459e-07
    rod_closure_m: 3.302818019079723e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 7.328701900705115e-06
    pelvis_stance_distance_m: 1.0749811383270469e-06
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.7314842181348142e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.6235174445768703e-10
    touchdown_foot_height_m: 1.428525839286543e-10
    impact_velocity_xy_mps: 3.485726707275205e-09
    impact_velocity_z_mps: 1.0055265731168106e-08
    average_sagittal_velocity_mps: 1.233457780358549e-13
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 4.8558046472635397e-11
  worst_violation: 7.328701900705115e-06
  forward_simulation:
    pelvis_deviation_m: 2.0255082458456436e-05
    swing_foot_deviation_m: 0.00017128876055375134
    forward_sim_deviation_m: 0.00017128876055375134
    integrator_steps: 189
  forward_sim_deviation_m: 0.00017128876055375134
  periodicity_residual: 2.604216842172491e-09
problem_key: 5e6cb9923a073690
