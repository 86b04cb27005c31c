problem:
  speed_mps: -0.8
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
iterations: 336
solve_time_s: 157.70270527899993
dynamics_time_s: 84.54100889096662
cost:
  total: 4136.322559807743
  torque: 3985.5630118225895
  posture: 150.7595479851536
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.185418740667522e-05
    stance_foot_height_m: 3.5838716914218804e-06
    rod_closure_m: 5.316851736658634e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0001192528665146797
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.599947414268263e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.376479812711544e-11
    touchdown_foot_height_m: 1.1575634895066855e-10
    impact_velocity_xy_mps: 3.1525605865666058e-09
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 4.3298697960381105e-15
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.107061274931766e-10
  worst_violation: 0.0001192528665146797
  forward_simulation:
    pelvis_deviation_m: 0.0005000165071075809
    swing_foot_deviation_m: 0.005567525180889354
    forward_sim_deviation_m: 0.005567525180889354
    integrator_steps: 203
  forward_sim_deviation_m: 0.005567525180889354
  periodicity_residual: 4.674231446344379e-09
problem_key: d2999d8ca013f71b
