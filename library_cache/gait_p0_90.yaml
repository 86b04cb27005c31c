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
    objective_scale: 0.1
    print_level: 0
status: solved
solver: ipopt
solver_status: Algorithm stopped at a point that was converged, not to "desired" tolerances,
  but to "acceptable" tolerances (see the acceptable-... options). (IPOPT status 1)
iterations: 411
solve_time_s: 136.42044045000148
dynamics_time_s: 69.18064433298787
cost:
  total: 3877.8641095207804
  torque: 3752.423316057607
  posture: 125.44079346317369
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.1946184356767e-06
    stance_foot_height_m: 1.8046921790443315e-06
    rod_closure_m: 3.241111823371057e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 2.5446876063178747e-05
    pelvis_stance_distance_m: 9.757417540612323e-09
    swing_foot_above_ground_m: 0.0
    average_torso_yaw_rad: 4.6668781712375096e-07
    swing_clearance_m: 8.26892301852844e-09
    touchdown_foot_pitch_rad: 5.4547560699860516e-11
    touchdown_foot_height_m: 1.460806545172666e-10
    impact_velocity_xy_mps: 3.212009572589226e-09
    impact_velocity_z_mps: 8.277099672326926e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 3.120153024838146e-10
  worst_violation: 2.5446876063178747e-05
  forward_simulation:
    pelvis_deviation_m: 3.141216717369839e-05
    swing_foot_deviation_m: 0.00046034135651615933
    forward_sim_deviation_m: 0.00046034135651615933
    integrator_steps: 191
  forward_sim_deviation_m: 0.00046034135651615933
  periodicity_residual: 4.120586094558121e-09
problem_key: c12ef22d0d141ad6
