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
    objective_scale: 0.1
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 282
solve_time_s: 110.73008187499727
dynamics_time_s: 55.17593308821961
cost:
  total: 3991.7128431155634
  torque: 3869.4815779927153
  posture: 122.23126512284793
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.5752064066474354e-06
    stance_foot_height_m: 3.0148685370226525e-06
    rod_closure_m: 2.9677804658234663e-10
    friction_cone_N: 9.742896235342968e-07
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 8.559881565217697e-05
    pelvis_stance_distance_m: 9.938738054771079e-09
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 4.47411561746696e-07
    swing_clearance_m: 4.760816879612051e-09
    touchdown_foot_pitch_rad: 4.113150380478277e-12
    touchdown_foot_height_m: 3.268151027580046e-11
    impact_velocity_xy_mps: 8.696140157224321e-10
    impact_velocity_z_mps: 9.558912328344604e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.140449956693601e-10
  worst_violation: 8.559881565217697e-05
  forward_simulation:
    pelvis_deviation_m: 3.757505270237448e-05
    swing_foot_deviation_m: 0.00031789277819247786
    forward_sim_deviation_m: 0.00031789277819247786
    integrator_steps: 185
  forward_sim_deviation_m: 0.00031789277819247786
  periodicity_residual: 1.0890688351139488e-09
problem_key: 6598499b9ae5468c
