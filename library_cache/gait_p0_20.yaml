problem:
  speed_mps: 0.2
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
iterations: 632
solve_time_s: 220.66274961300223
dynamics_time_s: 110.99575248724068
cost:
  total: 3556.389328160528
  torque: 3471.8561408538617
  posture: 84.5331873066663
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.9402321551501585e-06
    stance_foot_height_m: 1.587431560909347e-06
    rod_closure_m: 6.91831814059185e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 8.030444060308506e-06
    pelvis_stance_distance_m: 7.91570361924343e-07
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.7725675865721798e-07
    swing_clearance_m: 9.208769080615298e-09
    touchdown_foot_pitch_rad: 2.5103958854020793e-14
    touchdown_foot_height_m: 4.561023780880191e-11
    impact_velocity_xy_mps: 1.8924395488173484e-09
    impact_velocity_z_mps: 8.971074993979755e-09
    average_sagittal_velocity_mps: 5.551115123125783e-17
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.305398177388952e-10
  worst_violation: 8.030444060308506e-06
  forward_simulation:
    pelvis_deviation_m: 4.640950638157888e-05
    swing_foot_deviation_m: 0.0001750939097060009
    forward_sim_deviation_m: 0.0001750939097060009
    integrator_steps: 181
  forward_sim_deviation_m: 0.0001750939097060009
  periodicity_residual: 4.070754761054118e-09
problem_key: 47da4e0b4b654891
