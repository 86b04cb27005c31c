problem:
  speed_mps: -0.8
  lateral_speed_mps: -0.1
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
iterations: 11
solve_time_s: 10.683759130995895
dynamics_time_s: 2.7206693240077584
cost:
  total: 4760.324311984954
  torque: 4626.3369841909125
  posture: 133.98732779404133
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 2.5196895518247997e-06
    stance_foot_height_m: 2.329326354896799e-06
    rod_closure_m: 3.631841494211585e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 1.427340875700027e-05
    average_torso_yaw_rad: 4.843362819487163e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 1.3118509338391147e-12
    touchdown_foot_height_m: 6.951939024446574e-13
    impact_velocity_xy_mps: 4.5029605044710763e-13
    impact_velocity_z_mps: 0.0
    unit_quaternion: 9.08162434143378e-14
  worst_violation: 1.427340875700027e-05
  forward_simulation:
    pelvis_deviation_m: 2.1037403663264536e-05
    swing_foot_deviation_m: 0.0002423768014699929
    forward_sim_deviation_m: 0.0002423768014699929
    integrator_steps: 103
  forward_sim_deviation_m: 0.0002423768014699929
  periodicity_residual: 1.0203938991537598e-06
  dynamics_residual_N: 0.47464118459489235
  pair:
    periodicity_a_to_b: 3.497008882469288e-08
    periodicity_b_to_a: 1.0203938991537598e-06
    average_sagittal_velocity_mps: -0.8000000000000003
    average_lateral_velocity_mps: -0.10000000000000002
    average_sagittal_velocity_error_mps: 2.220446049250313e-16
    average_lateral_velocity_error_mps: 1.3877787807814457e-17
initial_guess: warm-primal-dual from one step
partner: gait_m0_80_vy_p0_10_h_p0_10
step_cost:
  total: 4730.259266456777
  torque: 4598.436522593747
  posture: 131.82274386302996
problem_key: 7c477145c2af0ac1
