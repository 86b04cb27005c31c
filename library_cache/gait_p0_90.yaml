problem:
  speed_mps: 0.9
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
iterations: 627
solve_time_s: 212.54556756500097
dynamics_time_s: 108.01245714987454
cost:
  total: 4031.5894962613925
  torque: 3903.927235199583
  posture: 127.66226106180962
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.0537015878275824e-05
    stance_foot_height_m: 3.2622049936786857e-06
    rod_closure_m: 3.082567756607091e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 6.919370577257444e-05
    pelvis_stance_distance_m: 9.690009905582997e-09
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 4.988327277426988e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 4.972415698124109e-08
    touchdown_foot_height_m: 6.706783683974038e-09
    impact_velocity_xy_mps: 1.5375559877378597e-08
    impact_velocity_z_mps: 8.836067433293238e-09
    average_sagittal_velocity_mps: 4.354294702579864e-13
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 6.950515718529005e-10
  worst_violation: 6.919370577257444e-05
  forward_simulation:
    pelvis_deviation_m: 0.0002655082086748529
    swing_foot_deviation_m: 0.0013880137064141418
    forward_sim_deviation_m: 0.0013880137064141418
    integrator_steps: 187
  forward_sim_deviation_m: 0.0013880137064141418
  periodicity_residual: 2.8001832519386483e-09
problem_key: 37878e5e68048d53
