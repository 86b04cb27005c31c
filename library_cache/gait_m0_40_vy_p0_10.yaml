problem:
  speed_mps: -0.4
  lateral_speed_mps: 0.1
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
iterations: 17
solve_time_s: 8.887204588994791
dynamics_time_s: 2.0316781450164854
cost:
  total: 3698.286832843089
  torque: 3593.5200519290347
  posture: 104.76678091405452
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 8.20853509470032e-08
    stance_foot_height_m: 5.884657266336246e-08
    rod_closure_m: 3.053746144843217e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.304753246951373e-08
    average_torso_yaw_rad: 3.082426895396591e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 6.09370553176613e-11
    touchdown_foot_height_m: 5.746660092231792e-12
    impact_velocity_xy_mps: 1.6196755048270006e-10
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.1730616478189404e-11
  worst_violation: 3.082426895396591e-07
  forward_simulation:
    pelvis_deviation_m: 6.798548049888314e-08
    swing_foot_deviation_m: 1.6973542967340356e-06
    forward_sim_deviation_m: 1.6973542967340356e-06
    integrator_steps: 110
  forward_sim_deviation_m: 1.6973542967340356e-06
  periodicity_residual: 4.571494294225431e-09
  dynamics_residual_N: 0.055743334251891596
  pair:
    periodicity_a_to_b: 4.4721101266631536e-09
    periodicity_b_to_a: 4.571494294225431e-09
    average_sagittal_velocity_mps: -0.400000000000006
    average_lateral_velocity_mps: 0.09999999999999573
    average_sagittal_velocity_error_mps: 5.995204332975845e-15
    average_lateral_velocity_error_mps: 4.274358644806853e-15
initial_guess: warm-primal-dual from one step
partner: gait_m0_40_vy_m0_10
step_cost:
  total: 3713.570065199827
  torque: 3606.7610108477675
  posture: 106.80905435205919
problem_key: 126caa6f77e8647f
