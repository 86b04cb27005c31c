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
    objective_scale: 0.1
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 373
solve_time_s: 136.79405138199945
dynamics_time_s: 67.64326633361634
cost:
  total: 3718.164741037893
  torque: 3595.863270705403
  posture: 122.30147033248964
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.338517158669619e-06
    stance_foot_height_m: 1.9540121566352653e-06
    rod_closure_m: 2.2869073301734488e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.7595651285655665e-05
    pelvis_stance_distance_m: 9.93989224262748e-09
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 3.6037343429371795e-07
    swing_clearance_m: 9.383204602197992e-09
    touchdown_foot_pitch_rad: 1.8440142814523893e-09
    touchdown_foot_height_m: 2.2528909293662025e-10
    impact_velocity_xy_mps: 8.742231181705522e-10
    impact_velocity_z_mps: 2.0010291201799646e-09
    average_sagittal_velocity_mps: 4.363176486776865e-14
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 6.113176631572514e-11
  worst_violation: 2.7595651285655665e-05
  forward_simulation:
    pelvis_deviation_m: 2.4636943216488572e-05
    swing_foot_deviation_m: 0.00033261227915790223
    forward_sim_deviation_m: 0.00033261227915790223
    integrator_steps: 196
  forward_sim_deviation_m: 0.00033261227915790223
  periodicity_residual: 9.22453446960958e-10
problem_key: 8aae1bc87a118769
