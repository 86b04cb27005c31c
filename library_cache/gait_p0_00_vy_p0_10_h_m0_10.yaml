problem:
  speed_mps: 0.0
  lateral_speed_mps: 0.1
  step_height_m: -0.1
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
iterations: 18
solve_time_s: 9.273975949996384
dynamics_time_s: 2.89719196002261
cost:
  total: 4341.4354734760545
  torque: 4268.6089074135725
  posture: 72.8265660624825
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.877762425411822e-06
    stance_foot_height_m: 1.1611213612192084e-06
    rod_closure_m: 1.0400302841162556e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.431258642653415e-06
    average_torso_yaw_rad: 2.3608008766973416e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.771827160238119e-11
    touchdown_foot_height_m: 2.5246749135732216e-12
    impact_velocity_xy_mps: 2.1451189349125377e-12
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.440892098500626e-15
  worst_violation: 8.431258642653415e-06
  forward_simulation:
    pelvis_deviation_m: 7.631149060973336e-06
    swing_foot_deviation_m: 6.958276130771945e-05
    forward_sim_deviation_m: 6.958276130771945e-05
    integrator_steps: 100
  forward_sim_deviation_m: 6.958276130771945e-05
  periodicity_residual: 1.676946218692743e-08
  dynamics_residual_N: 0.15691262124359895
  pair:
    periodicity_a_to_b: 1.5007949237533236e-08
    periodicity_b_to_a: 1.676946218692743e-08
    average_sagittal_velocity_mps: 3.469446951953614e-17
    average_lateral_velocity_mps: 0.10000000000000002
    average_sagittal_velocity_error_mps: 3.469446951953614e-17
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_p0_00_vy_m0_10_h_m0_10
step_cost:
  total: 4305.310261683522
  torque: 4233.613502933973
  posture: 71.69675874954922
problem_key: 01a8ad23f2e1cf2f
