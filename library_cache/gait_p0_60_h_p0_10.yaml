problem:
  speed_mps: 0.6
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
solve_time_s: 2.287741031999758
dynamics_time_s: 0.626911338957143
cost:
  total: 4723.848360794727
  torque: 4586.207705302937
  posture: 137.64065549179077
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.8110477214283716e-06
    stance_foot_height_m: 1.668242675591236e-06
    rod_closure_m: 2.828359768614064e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.1624882793793488e-05
    average_torso_yaw_rad: 5.365508193321857e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.135041086075186e-10
    touchdown_foot_height_m: 1.0116657511716198e-11
    impact_velocity_xy_mps: 2.4752262739458075e-11
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 1.4432899320127035e-15
    unit_quaternion: 6.294964549624638e-13
  worst_violation: 1.1624882793793488e-05
  forward_simulation:
    pelvis_deviation_m: 1.3209676232477968e-05
    swing_foot_deviation_m: 7.182948022444371e-05
    forward_sim_deviation_m: 7.182948022444371e-05
    integrator_steps: 101
  forward_sim_deviation_m: 7.182948022444371e-05
  periodicity_residual: 1.817246042534748e-08
  dynamics_residual_N: 0.48563768201483626
initial_guess: warm-primal-dual
problem_key: cf59a5b9894a512d
