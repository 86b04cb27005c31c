problem:
  speed_mps: 0.5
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
iterations: 367
solve_time_s: 138.31722675499987
dynamics_time_s: 70.94449724331389
cost:
  total: 3810.5184422813995
  torque: 3688.1910291610848
  posture: 122.32741312031474
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.653610361614712e-06
    stance_foot_height_m: 1.2879654990166634e-06
    rod_closure_m: 3.0828181118991438e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 5.6994102272278635e-05
    pelvis_stance_distance_m: 9.786601973260645e-09
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 5.248692150588812e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.099025149188806e-13
    touchdown_foot_height_m: 3.4131725223929266e-13
    impact_velocity_xy_mps: 2.7515219616636166e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.7120528045543324e-12
  worst_violation: 5.6994102272278635e-05
  forward_simulation:
    pelvis_deviation_m: 0.00014576598737284634
    swing_foot_deviation_m: 0.0004837615325183046
    forward_sim_deviation_m: 0.0004837615325183046
    integrator_steps: 202
  forward_sim_deviation_m: 0.0004837615325183046
  periodicity_residual: 2.700961676538327e-10
problem_key: dcea95f4f5e97c16
