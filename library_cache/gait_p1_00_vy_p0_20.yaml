problem:
  speed_mps: 1.0
  lateral_speed_mps: 0.2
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
iterations: 13
solve_time_s: 4.296409563998168
dynamics_time_s: 0.97647112802224
cost:
  total: 4219.699624080813
  torque: 4065.6626283999744
  posture: 154.03699568083817
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 1.686069610942753e-07
    stance_foot_height_m: 1.6860737516583013e-07
    rod_closure_m: 6.830469523322336e-11
    friction_cone_N: 4.919752411977153e-09
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 1.0495130918775075e-06
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 2.0532116018985872e-07
    average_torso_yaw_rad: 5.816831999665845e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.586196226177556e-11
    touchdown_foot_height_m: 1.8127582768201478e-12
    impact_velocity_xy_mps: 1.5659582246370374e-11
    impact_velocity_z_mps: 0.0
    unit_quaternion: 4.285460875053104e-14
  worst_violation: 1.0495130918775075e-06
  forward_simulation:
    pelvis_deviation_m: 5.858075962902229e-07
    swing_foot_deviation_m: 6.6373886023051344e-06
    forward_sim_deviation_m: 6.6373886023051344e-06
    integrator_steps: 96
  forward_sim_deviation_m: 6.6373886023051344e-06
  periodicity_residual: 4.474281389832413e-09
  dynamics_residual_N: 0.09986100868297854
  pair:
    periodicity_a_to_b: 4.474281389832413e-09
    periodicity_b_to_a: 4.421993882175457e-09
    average_sagittal_velocity_mps: 1.0000000000000002
    average_lateral_velocity_mps: 0.20000000000000004
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 2.7755575615628914e-17
initial_guess: warm-primal-dual
partner: gait_p1_00_vy_m0_20
step_cost:
  total: 4242.543421718029
  torque: 4090.5051224955464
  posture: 152.0382992224825
problem_key: a4c59fcb31b43e72
