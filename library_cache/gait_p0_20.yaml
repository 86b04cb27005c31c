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
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 560
solve_time_s: 259.9217768010003
dynamics_time_s: 138.7100045388088
cost:
  total: 3750.096839533069
  torque: 3662.40295174447
  posture: 87.69388778859914
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.312946577869075e-06
    stance_foot_height_m: 1.6684704665648198e-06
    rod_closure_m: 5.275143655225634e-09
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.0825517140166117e-05
    pelvis_stance_distance_m: 6.558590375238538e-07
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 1.1039108147069873e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.668133871937857e-09
    touchdown_foot_height_m: 7.674820175218589e-09
    impact_velocity_xy_mps: 9.891209222821276e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.6684544291176735e-13
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 6.58098020522857e-11
  worst_violation: 2.0825517140166117e-05
  forward_simulation:
    pelvis_deviation_m: 0.0003111526756049799
    swing_foot_deviation_m: 0.0011137557830301758
    forward_sim_deviation_m: 0.0011137557830301758
    integrator_steps: 196
  forward_sim_deviation_m: 0.0011137557830301758
  periodicity_residual: 1.0883217993473693e-08
problem_key: 11965a72051b1191
