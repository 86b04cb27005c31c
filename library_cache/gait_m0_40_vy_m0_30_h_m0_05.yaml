problem:
  speed_mps: -0.4
  lateral_speed_mps: -0.3
  step_height_m: -0.05
  step_time_s: 0.4
  num_knots: 11
  refined_end_intervals: 2
  collocation: lobatto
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
    cold_start: auto
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 1.0e-05
    second_stage_mu_init: 0.0001
    banded_stage_mu_init: 1.0e-07
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 20
solve_time_s: 10.88970261799841
dynamics_time_s: 3.0064346369326813
cost:
  total: 4142.406650473006
  torque: 4035.574104776163
  posture: 106.83254569684391
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.2252100164977797e-07
    stance_foot_height_m: 9.423765005150964e-08
    rod_closure_m: 5.132572145072345e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.5543115599312905e-07
    average_torso_yaw_rad: 3.1325723087445405e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.557981568271128e-11
    touchdown_foot_height_m: 6.106747052481154e-12
    impact_velocity_xy_mps: 8.885728958185624e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.884981308350689e-14
  worst_violation: 3.1325723087445405e-07
  forward_simulation:
    pelvis_deviation_m: 2.0886937793952308e-07
    swing_foot_deviation_m: 6.64328294575478e-07
    forward_sim_deviation_m: 6.64328294575478e-07
    integrator_steps: 102
  forward_sim_deviation_m: 6.64328294575478e-07
  periodicity_residual: 4.110535863077747e-09
  dynamics_residual_N: 0.09944562276348279
  pair:
    periodicity_a_to_b: 4.110535863077747e-09
    periodicity_b_to_a: 3.785748908802233e-09
    average_sagittal_velocity_mps: -0.39999999999999963
    average_lateral_velocity_mps: -0.30000000000000016
    average_sagittal_velocity_error_mps: 3.885780586188048e-16
    average_lateral_velocity_error_mps: 1.6653345369377348e-16
initial_guess: warm-primal-dual
partner: gait_m0_40_vy_p0_30_h_m0_05
step_cost:
  total: 4249.550167352826
  torque: 4140.039023960062
  posture: 109.51114339276437
problem_key: 048c4339c404beb2
