problem:
  speed_mps: 0.2
  lateral_speed_mps: 0.0
  step_height_m: 0.1
  step_time_s: 0.4
  num_knots: 18
  refined_end_intervals: 2
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  foot_distance_margin_m: 0.0001
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
  lift_off_pitch_rate: true
  swing_pitch_rate: false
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
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 9
solve_time_s: 2.8626390770004946
dynamics_time_s: 0.9447034130207612
cost:
  total: 4570.819910315806
  torque: 4474.643683428807
  posture: 96.17622688699883
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 3.0708113280680793e-06
    stance_foot_height_m: 1.3978289172475455e-06
    rod_closure_m: 2.759822370634879e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.045475950138574e-05
    average_torso_yaw_rad: 3.4675714963143013e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.173863148721882e-11
    touchdown_foot_height_m: 5.925732127209926e-12
    impact_velocity_xy_mps: 3.7138575548212316e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 6.13398221105399e-15
    unit_quaternion: 6.674438779441516e-12
  worst_violation: 1.045475950138574e-05
  forward_simulation:
    pelvis_deviation_m: 1.6330026042691208e-05
    swing_foot_deviation_m: 9.053373335266354e-05
    forward_sim_deviation_m: 9.053373335266354e-05
    integrator_steps: 101
  forward_sim_deviation_m: 9.053373335266354e-05
  periodicity_residual: 1.7304965238551517e-08
  dynamics_residual_N: 0.3253079832502088
initial_guess: warm-primal-dual
problem_key: 0802a8150b4d019b
