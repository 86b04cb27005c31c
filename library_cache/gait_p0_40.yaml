problem:
  speed_mps: 0.4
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
iterations: 208
solve_time_s: 65.20603312300227
dynamics_time_s: 34.04254750050677
cost:
  total: 3573.7848649264006
  torque: 3457.327623049905
  posture: 116.45724187649556
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2617531283815042e-06
    stance_foot_height_m: 7.954501977658346e-07
    rod_closure_m: 2.066152804403032e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 1.5797490934832403e-06
    pelvis_stance_distance_m: 7.619012103443623e-07
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 3.2653751682037036e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.713702603676793e-08
    touchdown_foot_height_m: 2.8668853263580374e-09
    impact_velocity_xy_mps: 2.7410060357087257e-08
    impact_velocity_z_mps: 2.785607522426403e-09
    average_sagittal_velocity_mps: 1.411093464298574e-13
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 4.7502870526017205e-09
  worst_violation: 1.5797490934832403e-06
  forward_simulation:
    pelvis_deviation_m: 1.582630240806956e-05
    swing_foot_deviation_m: 0.0001366817570075249
    forward_sim_deviation_m: 0.0001366817570075249
    integrator_steps: 184
  forward_sim_deviation_m: 0.0001366817570075249
  periodicity_residual: 3.3298808682635794e-08
problem_key: a39b24e2dde4b4e7
