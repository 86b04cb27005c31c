problem:
  speed_mps: 0.0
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
iterations: 163
solve_time_s: 62.65707868299796
dynamics_time_s: 33.84017907146335
cost:
  total: 3572.1594176423687
  torque: 3497.814629929969
  posture: 74.34478771239948
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.746258794874336e-07
    stance_foot_height_m: 8.458650717357852e-08
    rod_closure_m: 1.1135692368213768e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 4.5235605830584724e-07
    pelvis_stance_distance_m: 2.3148310912546322e-07
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 5.994910467024307e-08
    swing_clearance_m: 8.838025922219828e-09
    touchdown_foot_pitch_rad: 1.1527293513974908e-09
    touchdown_foot_height_m: 1.9444366256005097e-10
    impact_velocity_xy_mps: 5.3903300989421865e-09
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.8617919705921082e-14
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 8.479081881063166e-10
  worst_violation: 4.746258794874336e-07
  forward_simulation:
    pelvis_deviation_m: 9.025263617687077e-07
    swing_foot_deviation_m: 6.203920574778211e-06
    forward_sim_deviation_m: 6.203920574778211e-06
    integrator_steps: 168
  forward_sim_deviation_m: 6.203920574778211e-06
  periodicity_residual: 7.555158443306453e-09
problem_key: d372f35e6cad1f27
