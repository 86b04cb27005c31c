problem:
  speed_mps: -0.9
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
iterations: 326
solve_time_s: 115.21147591599947
dynamics_time_s: 56.97425645240219
cost:
  total: 3844.6523734656234
  torque: 3718.639720197715
  posture: 126.01265326790814
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.581535419517779e-06
    stance_foot_height_m: 2.0523553544357642e-06
    rod_closure_m: 2.3331725440556284e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 5.598201982898177e-06
    pelvis_stance_distance_m: 9.947101142770975e-09
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 3.7374911828185614e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.666814456973012e-13
    touchdown_foot_height_m: 6.957281972752583e-13
    impact_velocity_xy_mps: 1.4925171100142415e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.220446049250313e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.0872192862952943e-14
  worst_violation: 5.598201982898177e-06
  forward_simulation:
    pelvis_deviation_m: 3.614588090058982e-05
    swing_foot_deviation_m: 0.0009454706590610743
    forward_sim_deviation_m: 0.0009454706590610743
    integrator_steps: 192
  forward_sim_deviation_m: 0.0009454706590610743
  periodicity_residual: 5.2016169149737834e-12
problem_key: e43ee3481099cbdc
