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
    objective_scale: 0.1
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 272
solve_time_s: 91.29417222200209
dynamics_time_s: 45.44524828486465
cost:
  total: 3781.217670247198
  torque: 3651.2115912379463
  posture: 130.00607900925158
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.329585708145011e-06
    stance_foot_height_m: 1.9122029732906998e-06
    rod_closure_m: 4.3698611396081333e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 4.9733703788801265e-05
    pelvis_stance_distance_m: 9.965870795269893e-09
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 3.871777975636946e-07
    swing_clearance_m: 8.806666035310329e-09
    touchdown_foot_pitch_rad: 1.0012369853832552e-10
    touchdown_foot_height_m: 8.35650021402401e-11
    impact_velocity_xy_mps: 2.027866621406836e-09
    impact_velocity_z_mps: 8.992266264939985e-09
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.9052137645303446e-10
  worst_violation: 4.9733703788801265e-05
  forward_simulation:
    pelvis_deviation_m: 2.0615958703178136e-05
    swing_foot_deviation_m: 0.00011734599718015931
    forward_sim_deviation_m: 0.00011734599718015931
    integrator_steps: 181
  forward_sim_deviation_m: 0.00011734599718015931
  periodicity_residual: 3.927309866202933e-09
problem_key: 144a1504dcb6743f
