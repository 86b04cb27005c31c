problem:
  speed_mps: 0.5
  step_time_s: 0.4
  num_knots: 8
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
    print_level: 0
status: solved
solver: ipopt
solver_status: kSolutionFound (solver code 0)
iterations: 614
solve_time_s: 246.26222966800015
dynamics_time_s: 63.61824934268407
cost:
  total: 3601.928200100959
  torque: 3482.0216194212762
  posture: 119.90658067968313
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.679593861847686e-05
    stance_foot_height_m: 1.0700569560963269e-05
    rod_closure_m: 1.5280909870796222e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.3314641400845604e-05
    pelvis_stance_distance_m: 0.00010604851000795001
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 6.649020456390769e-07
    swing_clearance_m: 9.975217096780398e-09
    touchdown_foot_pitch_rad: 1.1899515203229191e-13
    touchdown_foot_height_m: 3.5407093923467414e-13
    impact_velocity_xy_mps: 6.115751540738019e-16
    impact_velocity_z_mps: 9.902785702564643e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.1102230246251565e-16
  worst_violation: 0.00010604851000795001
  forward_simulation:
    pelvis_deviation_m: 0.0005004762189218298
    swing_foot_deviation_m: 0.00908929351446099
    forward_sim_deviation_m: 0.00908929351446099
    integrator_steps: 114
  forward_sim_deviation_m: 0.00908929351446099
  periodicity_residual: 3.1086244689504383e-15
problem_key: 6ca5e17f03c2e5df
