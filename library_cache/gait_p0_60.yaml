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
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 509
solve_time_s: 148.5528956900016
dynamics_time_s: 81.77280037180026
cost:
  total: 3649.3348513738497
  torque: 3529.126457098689
  posture: 120.2083942751607
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.1397501432661734e-06
    stance_foot_height_m: 1.3656583983043258e-06
    rod_closure_m: 2.0679669088252695e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 8.110251876555785e-05
    pelvis_stance_distance_m: 6.945990533857582e-07
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 3.4891649593670956e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.6435582636592784e-11
    touchdown_foot_height_m: 1.6604990715762824e-09
    impact_velocity_xy_mps: 5.01522401386012e-09
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 3.8413716652030416e-14
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.9555387854051105e-09
  worst_violation: 8.110251876555785e-05
  forward_simulation:
    pelvis_deviation_m: 4.659194342507059e-05
    swing_foot_deviation_m: 0.0007122339346938222
    forward_sim_deviation_m: 0.0007122339346938222
    integrator_steps: 186
  forward_sim_deviation_m: 0.0007122339346938222
  periodicity_residual: 2.3785835967515823e-08
problem_key: c83696952731fbe6
