problem:
  speed_mps: -0.2
  step_time_s: 0.4
  num_knots: 16
  stance: right
  posture_weight: 30000.0
  friction_coefficient: 0.6
  swing_clearance_m: 0.15
  min_foot_distance_m: 0.2
  pelvis_stance_distance_m:
  - 0.5
  - 1.0
  impact_vz_range_mps:
  - -1.0
  - 0.0
  swing_foot_pitch: whole_swing
  stance_width_m: 0.27
  solver:
    name: ipopt
    hessian: exact
    exact_mu_init: 0.0001
    tolerance: 1.0e-06
    max_iterations: 3000
    acceptable_cost_change: 1.0e-05
    objective_scale: 0.1
    print_level: 0
    primal_dual_warm_start: true
    warm_start_mu_init: 0.0001
    warm_start_bound_push: 1.0e-06
    warm_start_mult_bound_push: 1.0e-06
    warm_start_max_iterations: 200
status: solved
solver: ipopt
solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
  the convergence tolerances (can be specified by options). (IPOPT status 0, exact
  Hessian)
iterations: 22
solve_time_s: 6.221955259999959
dynamics_time_s: 3.8063172070064866
cost:
  total: 3523.352262051587
  torque: 3453.3423332841417
  posture: 70.00992876744519
validation:
  num_samples: 201
  max_violation:
    stance_foot_drift_m: 9.552726306996662e-06
    stance_foot_height_m: 2.983061127795339e-06
    rod_closure_m: 2.5212421039810806e-10
    friction_cone_N: 0.0
    normal_force_N: 0.0
    stance_toe_torque_Nm: 0.0
    torque_limits_Nm: 0.0
    joint_limits_rad: 0.0
    joint_speed_limits_radps: 0.0
    foot_distance_m: 0.0
    pelvis_stance_distance_m: 0.0
    swing_foot_above_ground_m: 0.0
    swing_foot_pitch_rad: 8.464183174151106e-05
    average_torso_yaw_rad: 5.335121441554975e-07
    swing_clearance_m: 0.0
    touchdown_foot_pitch_rad: 7.795753942068739e-13
    touchdown_foot_height_m: 1.9181808919022103e-12
    impact_velocity_xy_mps: 2.929860798417394e-10
    impact_velocity_z_mps: 0.0
    average_sagittal_velocity_mps: 2.7755575615628914e-17
    average_lateral_velocity_mps: 0.0
    unit_quaternion: 2.290034828433818e-11
  worst_violation: 8.464183174151106e-05
  forward_simulation:
    pelvis_deviation_m: 0.00029270577039994223
    swing_foot_deviation_m: 0.003021731727714312
    forward_sim_deviation_m: 0.003021731727714312
    integrator_steps: 184
  forward_sim_deviation_m: 0.003021731727714312
  periodicity_residual: 4.692440880305071e-10
  dynamics_residual_N: 2.778838256645031
initial_guess: warm-primal-dual
problem_key: 4f03b35cec6d4956
