problem:
  speed_mps: 0.2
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
iterations: 16
solve_time_s: 4.115972530998988
dynamics_time_s: 0.9083670780310058
cost:
  total: 3758.0432996726895
  torque: 3691.1914908566655
  posture: 66.85180881602432
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 7.539828546232474e-08
    stance_foot_height_m: 3.774738502326791e-08
    rod_closure_m: 3.50005580074253e-11
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 9.149963286965748e-08
    average_torso_yaw_rad: 2.758033984095326e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 2.77102351527956e-12
    touchdown_foot_height_m: 2.6069424396979457e-13
    impact_velocity_xy_mps: 1.69735598189516e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 1.0820233597996776e-12
  worst_violation: 2.758033984095326e-07
  forward_simulation:
    pelvis_deviation_m: 1.0333768808139416e-07
    swing_foot_deviation_m: 1.8077633727454053e-06
    forward_sim_deviation_m: 1.8077633727454053e-06
    integrator_steps: 109
  forward_sim_deviation_m: 1.8077633727454053e-06
  periodicity_residual: 4.387937235783568e-09
  dynamics_residual_N: 0.031639112499647126
  pair:
    periodicity_a_to_b: 4.3326804366472516e-09
    periodicity_b_to_a: 4.387937235783568e-09
    average_sagittal_velocity_mps: 0.19999999999999948
    average_lateral_velocity_mps: 0.09999999999999978
    average_sagittal_velocity_error_mps: 5.273559366969494e-16
    average_lateral_velocity_error_mps: 2.220446049250313e-16
initial_guess: warm-primal-dual from one step
partner: gait_p0_20_vy_m0_10
step_cost:
  total: 3760.5977329232373
  torque: 3693.8863866911397
  posture: 66.71134623209774
problem_key: d9f2dd944c2c41f9
