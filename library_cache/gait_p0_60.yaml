problem:
  speed_mps: 0.6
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
iterations: 459
solve_time_s: 147.6188586649987
dynamics_time_s: 78.11314925117404
cost:
  total: 3652.203582348362
  torque: 3529.4799030200816
  posture: 122.72367932828062
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.237580999877366e-06
    stance_foot_height_m: 1.866507149006491e-06
    rod_closure_m: 1.923804449077693e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 1.3214375259307243e-05
    pelvis_stance_distance_m: 5.23440204514003e-07
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 3.683694282821757e-07
    swing_clearance_m: 9.654062188557688e-09
    touchdown_foot_pitch_rad: 1.7858741492969386e-11
    touchdown_foot_height_m: 3.2738950439537007e-12
    impact_velocity_xy_mps: 1.6111328317257225e-10
    impact_velocity_z_mps: 9.080429297370074e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.577560470091612e-11
  worst_violation: 1.3214375259307243e-05
  forward_simulation:
    pelvis_deviation_m: 2.969591104210943e-05
    swing_foot_deviation_m: 0.00045376093314149413
    forward_sim_deviation_m: 0.00045376093314149413
    integrator_steps: 193
  forward_sim_deviation_m: 0.00045376093314149413
  periodicity_residual: 1.6203516306489973e-10
problem_key: 4f881ceaa654168f
