problem:
  speed_mps: 0.0
  lateral_speed_mps: -0.1
  step_height_m: -0.1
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
iterations: 13
solve_time_s: 6.349400937004248
dynamics_time_s: 1.705013568061986
cost:
  total: 4335.254870968201
  torque: 4261.7779998384285
  posture: 73.47687112977272
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.1096104535202045e-07
    stance_foot_height_m: 7.38898476848604e-08
    rod_closure_m: 6.176126277068761e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 7.142319599469344e-08
    average_torso_yaw_rad: 2.398092130477753e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 5.932236550141835e-11
    touchdown_foot_height_m: 5.362654764695662e-12
    impact_velocity_xy_mps: 1.3983638899595086e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 8.659739592076221e-15
  worst_violation: 2.398092130477753e-07
  forward_simulation:
    pelvis_deviation_m: 1.3884663289145243e-07
    swing_foot_deviation_m: 1.0763980116830222e-06
    forward_sim_deviation_m: 1.0763980116830222e-06
    integrator_steps: 111
  forward_sim_deviation_m: 1.0763980116830222e-06
  periodicity_residual: 4.2591222007559715e-09
  dynamics_residual_N: 0.0418303201265946
  pair:
    periodicity_a_to_b: 4.2591222007559715e-09
    periodicity_b_to_a: 4.180893471705804e-09
    average_sagittal_velocity_mps: 0.0
    average_lateral_velocity_mps: -0.09999999999999999
    average_sagittal_velocity_error_mps: 0.0
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_p0_10_h_m0_10
step_cost:
  total: 4371.112183271678
  torque: 4296.788343454646
  posture: 74.32383981703258
problem_key: 5c93d7302d4873c4
