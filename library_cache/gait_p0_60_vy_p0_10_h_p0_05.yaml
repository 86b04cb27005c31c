problem:
  speed_mps: 0.6
  lateral_speed_mps: 0.1
  step_height_m: 0.05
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
iterations: 15
solve_time_s: 4.312752295998507
dynamics_time_s: 0.9481082530182903
cost:
  total: 4293.529312914647
  torque: 4155.044456389565
  posture: 138.48485652508202
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.6529556697009173e-07
    stance_foot_height_m: 9.740874902519625e-08
    rod_closure_m: 9.539569134631165e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.1796010736894534e-07
    average_torso_yaw_rad: 4.5010167278535483e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.328581159628902e-13
    touchdown_foot_height_m: 2.4148044674987545e-13
    impact_velocity_xy_mps: 1.3655803267689781e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 2.220446049250313e-15
  worst_violation: 4.5010167278535483e-07
  forward_simulation:
    pelvis_deviation_m: 6.170853223543468e-07
    swing_foot_deviation_m: 1.0613241875708837e-05
    forward_sim_deviation_m: 1.0613241875708837e-05
    integrator_steps: 103
  forward_sim_deviation_m: 1.0613241875708837e-05
  periodicity_residual: 4.007704834663173e-09
  dynamics_residual_N: 0.172736274950676
  pair:
    periodicity_a_to_b: 4.007704834663173e-09
    periodicity_b_to_a: 3.955484384476904e-09
    average_sagittal_velocity_mps: 0.6
    average_lateral_velocity_mps: 0.10000000000000002
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_60_vy_m0_10_h_p0_05
step_cost:
  total: 4302.5665121695065
  torque: 4165.822693585502
  posture: 136.74381858400474
problem_key: 4e2468c5ef9403bc
