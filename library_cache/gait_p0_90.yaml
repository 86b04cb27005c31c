problem:
  speed_mps: 0.9
  lateral_speed_mps: 0.0
  step_height_m: 0.0
  step_time_s: 0.4
  num_knots: 18
  refined_end_intervals: 2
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
  lift_off_pitch_rate: true
  stance_width_m: 0.27
  solver:
    name: ipopt
    hessian: exact
    compiled: true
    exact_mu_init: 0.0001
    cold_start: touchdown_first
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
iterations: 50
solve_time_s: 13.972720282999944
dynamics_time_s: 4.3977964999721735
cost:
  total: 4090.1451137339805
  torque: 3958.3760719995107
  posture: 131.76904173446954
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.289773079269808e-06
    stance_foot_height_m: 1.1589772340933613e-06
    rod_closure_m: 1.3468848258924027e-10
    friction_cone_N: 5.520872117016145e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 6.542793652253298e-05
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.536253976169361e-06
    average_torso_yaw_rad: 6.199078082184516e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 9.548054032923668e-11
    touchdown_foot_height_m: 1.3351209027234745e-11
    impact_velocity_xy_mps: 2.029748313869817e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.1094237467877974e-15
    unit_quaternion: 2.8241853300414732e-12
  worst_violation: 6.542793652253298e-05
  forward_simulation:
    pelvis_deviation_m: 8.322533913900602e-06
    swing_foot_deviation_m: 4.782313972380042e-05
    forward_sim_deviation_m: 4.782313972380042e-05
    integrator_steps: 219
  forward_sim_deviation_m: 4.782313972380042e-05
  periodicity_residual: 1.7221442938364362e-08
  dynamics_residual_N: 0.5764135018645167
initial_guess: warm-primal-dual
problem_key: 6fcfc0b739eacf09
