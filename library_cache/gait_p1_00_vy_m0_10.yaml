problem:
  speed_mps: 1.0
  lateral_speed_mps: -0.1
  step_height_m: 0.0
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
iterations: 11
solve_time_s: 3.8534867099951953
dynamics_time_s: 0.8900361690248246
cost:
  total: 4190.89870900553
  torque: 4050.413963098108
  posture: 140.48474590742177
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.7312660091639565e-07
    stance_foot_height_m: 1.7312505781741372e-07
    rod_closure_m: 7.064271390078147e-11
    friction_cone_N: 4.263370054013367e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.6366688808465602e-07
    average_torso_yaw_rad: 5.797399968377956e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.239109571100003e-12
    touchdown_foot_height_m: 7.459033390944114e-13
    impact_velocity_xy_mps: 1.0118562021252386e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.796163466380676e-14
  worst_violation: 5.797399968377956e-07
  forward_simulation:
    pelvis_deviation_m: 5.078329370230635e-07
    swing_foot_deviation_m: 4.109436063902084e-06
    forward_sim_deviation_m: 4.109436063902084e-06
    integrator_steps: 98
  forward_sim_deviation_m: 4.109436063902084e-06
  periodicity_residual: 4.428625022256938e-09
  dynamics_residual_N: 0.13662099571997288
  pair:
    periodicity_a_to_b: 4.403746256542718e-09
    periodicity_b_to_a: 4.428625022256938e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: -0.10000000000000002
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p1_00_vy_p0_10
step_cost:
  total: 4179.84899610114
  torque: 4038.343515752242
  posture: 141.50548034889763
problem_key: d344760ccd1a5891
