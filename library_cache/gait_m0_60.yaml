problem:
  speed_mps: -0.6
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
iterations: 97
solve_time_s: 34.82311699599995
dynamics_time_s: 18.440947778119153
cost:
  total: 4249.878655039718
  torque: 4054.961462671267
  posture: 194.91719236845083
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.5022306859346912e-05
    stance_foot_height_m: 4.48850387273908e-06
    rod_closure_m: 4.060183189658062e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 9.271581009134833e-06
    pelvis_stance_distance_m: 9.65490465354435e-09
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 7.0654033157945e-08
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.068311589386423e-12
    touchdown_foot_height_m: 3.288763705810993e-11
    impact_velocity_xy_mps: 5.243558920398073e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 5.551115123125783e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 4.925548857670492e-11
  worst_violation: 1.5022306859346912e-05
  forward_simulation:
    pelvis_deviation_m: 0.00036805641678370327
    swing_foot_deviation_m: 0.0015005705599196067
    forward_sim_deviation_m: 0.0015005705599196067
    integrator_steps: 183
  forward_sim_deviation_m: 0.0015005705599196067
  periodicity_residual: 1.044663994198558e-09
problem_key: 9b6bd3a98d08111f
