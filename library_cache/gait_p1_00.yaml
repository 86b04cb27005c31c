problem:
  speed_mps: 1.0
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
iterations: 558
solve_time_s: 270.4838942289989
dynamics_time_s: 145.1630145132185
cost:
  total: 3986.1600954070896
  torque: 3862.773188940013
  posture: 123.38690646707651
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.558083595701534e-06
    stance_foot_height_m: 2.5957888631841786e-06
    rod_closure_m: 2.5259749847350577e-10
    friction_cone_N: 9.751912491973158e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 6.702619813800381e-05
    pelvis_stance_distance_m: 1.0103569536568102e-08
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 4.913253193856125e-07
    swing_clearance_m: 9.91364720870358e-09
    touchdown_foot_pitch_rad: 2.1419065302142478e-09
    touchdown_foot_height_m: 6.181420861284259e-10
    impact_velocity_xy_mps: 5.925874839440848e-09
    impact_velocity_z_mps: 1.3090678763205688e-08
    average_sagittal_velocity_mps: 6.128431095930864e-14
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 8.57847126667366e-11
  worst_violation: 6.702619813800381e-05
  forward_simulation:
    pelvis_deviation_m: 3.485906511742272e-05
    swing_foot_deviation_m: 0.00023040109998184038
    forward_sim_deviation_m: 0.00023040109998184038
    integrator_steps: 205
  forward_sim_deviation_m: 0.00023040109998184038
  periodicity_residual: 9.88032833326713e-09
problem_key: 19340bb6c0bc0223
