problem:
  speed_mps: -0.8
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
  swing_foot_pitch: whole_swing
  stance_width_m: 0.27
  solver:
    name: ipopt
    hessian: exact
    exact_mu_init: 0.0001
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 20
solve_time_s: 5.536390872000084
dynamics_time_s: 3.3640457219999007
cost:
  total: 3790.2813540853685
  torque: 3676.406810709051
  posture: 113.87454337631739
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 4.106646854351581e-05
    stance_foot_height_m: 1.129817257784077e-05
    rod_closure_m: 6.094043047966125e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.111383619522081e-05
    average_torso_yaw_rad: 1.2764267209104847e-06
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.344200957927477e-14
    touchdown_foot_height_m: 9.330522465766933e-13
    impact_velocity_xy_mps: 2.874286919585245e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.1102230246251565e-16
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 1.3034018309099338e-12
  worst_violation: 8.111383619522081e-05
  forward_simulation:
    pelvis_deviation_m: 0.00022616526152829686
    swing_foot_deviation_m: 0.002720466225317612
    forward_sim_deviation_m: 0.002720466225317612
    integrator_steps: 180
  forward_sim_deviation_m: 0.002720466225317612
  periodicity_residual: 9.44939682057111e-11
  dynamics_residual_N: 5.273740990678171
initial_guess: warm-primal-dual
problem_key: 8d8285e8c9e484af
