format_version: 2
entries:
- speed_mps: -1.0
  problem_key: 97f6b245e70087b1
  stem: gait_m1_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.90 m/s
  cost:
    total: 4036.9170412011676
    torque: 3905.640241446726
    posture: 131.2767997544417
  solve_time_s: 5.82051308500013
  iterations: 23
  sha256:
    gait_m1_00.yaml: 8d0fac5a5560f24b645c2a354353edc4fab5c347ba26d0fdc5ec765fca1b4dba
    gait_m1_00.npz: 9b8b86452e8be39d77e33be5b0e0748a0526ad329a9661074e678ada18a9c7fc
    gait_m1_00_fit.npz: d8d8470b2e6ed536fd15035da986fb157613168dfa5edd72939064d08410d450
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: -0.9
  problem_key: a10b053d5e905b0c
  stem: gait_m0_90
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 3949.802565347215
    torque: 3818.3339432432435
    posture: 131.4686221039714
  solve_time_s: 4.278758250002284
  iterations: 21
  sha256:
    gait_m0_90.yaml: 52a0150d4f8281e1fa440a9e08bc02de09e62825ba82b2a5d0590db69d1676b0
    gait_m0_90.npz: 316b05a2327d3a267ec48c6b101b01c7cb63404f6c10eb0ecd9fcd1bd60b306c
    gait_m0_90_fit.npz: 964c1191b8970e941c3658784c7fcec20ba2bc9eeae1f3bd3c69a41d6ebc1dd4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.9
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: -0.8
  problem_key: 12bdf5f5bb8c6a2d
  stem: gait_m0_80
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.70 m/s
  cost:
    total: 3874.874467419743
    torque: 3743.6149356552696
    posture: 131.259531764473
  solve_time_s: 5.6051658210017195
  iterations: 27
  sha256:
    gait_m0_80.yaml: 5abe71caed3eacd9cdfdde9ed28235213ebb4f71615d4597327806ee04443271
    gait_m0_80.npz: f288ff217955a83d0c6c0083afa295391f47e44e727e24a3f451b861d157b052
    gait_m0_80_fit.npz: f2f067b673f87bc119ad95772317a2833c332a494336c2563313716da4e3b3db
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: -0.7
  problem_key: 4f9b4ee4b9665e18
  stem: gait_m0_70
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 3811.1307727255194
    torque: 3680.411567166072
    posture: 130.7192055594473
  solve_time_s: 4.648699691002548
  iterations: 23
  sha256:
    gait_m0_70.yaml: 149d152b16c9097347f9ee8a0548b1a3cad34a0ccae17cc401613d4aa2b0c931
    gait_m0_70.npz: 7d3d08ed12e75f418e2eb3d7438d3944396704cb3c915cd7baa5f6129581cc92
    gait_m0_70_fit.npz: d3e4378e2070e1872af83aba4d231075f1ee9a34d2cb83c715945a6643c3a56d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.7
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: -0.6
  problem_key: 3d7d267e30b1ddbf
  stem: gait_m0_60
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s
  cost:
    total: 3757.4555434961153
    torque: 3628.105840367465
    posture: 129.3497031286501
  solve_time_s: 8.1882421779992
  iterations: 26
  sha256:
    gait_m0_60.yaml: dc63da0adab1c3b0be2fc4b56b2cdba2b1ea492e1f3b41ae63ae2c6ff5917d86
    gait_m0_60.npz: e7ef7c0001f120d0fc35282ae5fb26f6b74df975fe7335567215d58a57bb5c4e
    gait_m0_60_fit.npz: 64b653e30043f48c6e80d347477d7eb2dd30852e5ff3952235f73de5a45a66a3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: -0.5
  problem_key: 5f3e3bae7c1e5f04
  stem: gait_m0_50
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 3714.9715708622025
    torque: 3588.6358605029145
    posture: 126.33571035928789
  solve_time_s: 10.031480525001825
  iterations: 36
  sha256:
    gait_m0_50.yaml: 160ca3c7754f724071f88d8ca35acd4b16bf7b21d2b3db720735c5b5ff7eceee
    gait_m0_50.npz: f5489ad1af527a033cc449ccc684e10df487a80e4be5a47c18adcf0b0b97a123
    gait_m0_50_fit.npz: e2e0a6b70d73f26ead3ae97daada33b428e8510e1391e1e24b1b2e70655e040c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: -0.4
  problem_key: b3cecec9f9e83f46
  stem: gait_m0_40
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.30 m/s
  cost:
    total: 3684.222204439949
    torque: 3563.822595671496
    posture: 120.39960876845316
  solve_time_s: 6.275670432998595
  iterations: 25
  sha256:
    gait_m0_40.yaml: 4098efdd98f47c52601769c1a02dfce088551b2322b967cfa8ece3a0b797bcc2
    gait_m0_40.npz: 833f02f9242bf76b18600768ea32f2f55fc0189679aaf841c902aaf6f2e8c250
    gait_m0_40_fit.npz: b61f1f32ab9f87977e8e7f77123f365a9dadcc3b65b0595cc783145edac14cab
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: -0.3
  problem_key: 5d1f2203a03a0a73
  stem: gait_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 3670.414053880923
    torque: 3572.58596177102
    posture: 97.82809210990322
  solve_time_s: 6.739574671999435
  iterations: 28
  sha256:
    gait_m0_30.yaml: e8702ff951069b496758c4d1bfaa9e44147d381fbcc146764c0d15758224e8b5
    gait_m0_30.npz: 5207c3bc906e4b4b0173fda3656f6c3aed4811d5c36f757e78cb89dde7a55e97
    gait_m0_30_fit.npz: 218070526acb94512b7b5cd4d4f37016eb82aaaf2ab7b442a2d25f3e5ee36482
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.3
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: -0.2
  problem_key: 6787fc7afbb80d45
  stem: gait_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.10 m/s
  cost:
    total: 3676.4491966113765
    torque: 3595.6358285740102
    posture: 80.8133680373663
  solve_time_s: 7.228000710998458
  iterations: 28
  sha256:
    gait_m0_20.yaml: b2f497d86c4808dbf4bfcdfd11b459279ed93f9f123db5d05c411a292c053b13
    gait_m0_20.npz: 143feaa876e7166ff6c83c69170c764bb36a070294c663f8c1abbd26c2be0d32
    gait_m0_20_fit.npz: c0964eee6b43523958ae735480b075ed2d82199ca5158e23939283fc0fb41296
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: -0.1
  problem_key: acb830bb58cb1954
  stem: gait_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3685.7473442102337
    torque: 3613.0667169207013
    posture: 72.68062728953257
  solve_time_s: 12.139487363001535
  iterations: 35
  sha256:
    gait_m0_10.yaml: 02742c01d5c4f7f32b98f9d57dfdc63fef868e60eab47e8a4873bfb4bfb8f701
    gait_m0_10.npz: fa36e0d0635b8446a2f650fce1ddc96810bb5ff28b43e42b68448f7d0759a8ca
    gait_m0_10_fit.npz: 9cbb3e3e5d2838d4494570429ddc5e1bf449a949746a51eb0651908c9a6bb899
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.1
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: 0.0
  problem_key: 5c60bf8dc389f3e1
  stem: gait_p0_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: cold
  cost:
    total: 3694.28881171006
    torque: 3623.9644741380703
    posture: 70.32433757199006
  solve_time_s: 13.401756189996377
  iterations: 87
  sha256:
    gait_p0_00.yaml: 8a7e552bcf3e212056d160b16f4a4a2d058e5065c0ebb43bbb5d34fae6d52f19
    gait_p0_00.npz: 03d38851836476951c5837e6fd6fef3c72de69c11664ab9061f30319327bb761
    gait_p0_00_fit.npz: 62bbdd007aed68a4aa925e9ff7a86633fc765f95e71cb11a19ebbf769ac309c9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: 0.1
  problem_key: 6d23eb1a37e8924b
  stem: gait_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3701.2983814614227
    torque: 3628.209542165042
    posture: 73.08883929638091
  solve_time_s: 7.681660024001758
  iterations: 23
  sha256:
    gait_p0_10.yaml: 5578cc903e6689551dd7bc0bfb4fb83fd81337779f58e9a27b44ba9492167100
    gait_p0_10.npz: f99afc93712962ee2fb232aef434bdc132471689fa4a4c804be0172a6485da05
    gait_p0_10_fit.npz: 59a2791dbe29e5412d7b249b3e03b64e833a96ed75e80ffc911576dae09c3937
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.1
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: 0.2
  problem_key: 7d0e82943442e95c
  stem: gait_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.10 m/s
  cost:
    total: 3707.114788637649
    torque: 3626.375388410489
    posture: 80.73940022715966
  solve_time_s: 7.28817166799854
  iterations: 22
  sha256:
    gait_p0_20.yaml: 0b99a6d418a7b095cb8e3c273cb0cbc4dbf0251f631cc8dd7509e370efea593c
    gait_p0_20.npz: 3c6a96c2f97d80e854d09da7a495cb67441ee5932ee3113b0f51db5981b150aa
    gait_p0_20_fit.npz: 136222face15aed32a350d9c8ad9c92f6c1aed6b87c34563d07214de0cd57d4a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: 0.3
  problem_key: 96d7a761af8af8de
  stem: gait_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 3715.961658417485
    torque: 3619.2146440312063
    posture: 96.747014386279
  solve_time_s: 8.046356096998352
  iterations: 34
  sha256:
    gait_p0_30.yaml: 4880ea489610673b5bf80526e5e326b34cc666ff0b0b1a6f0fae304c03674620
    gait_p0_30.npz: 4f4130a7b5d1932aa13a33db5c196b0deff077d14a16cec2b957a007f2d7574a
    gait_p0_30_fit.npz: 51c4b5caa40e3e87fa2e8f21c819e80d08f705e234e326a19c55654e1cb4fe10
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.3
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: 0.4
  problem_key: b32a7892c8993acb
  stem: gait_p0_40
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.30 m/s
  cost:
    total: 3744.907323818273
    torque: 3626.3524208860294
    posture: 118.55490293224373
  solve_time_s: 7.975191641999118
  iterations: 27
  sha256:
    gait_p0_40.yaml: 657174b0cd8c53038634f775341a218034bfa65471f3f51be12ee717e52c7801
    gait_p0_40.npz: b6c07b85f000712d89eb7992e40238ff35d12dadfbd6a450c9e0cba7b544bdba
    gait_p0_40_fit.npz: 21a5521de919cc99c40331df52d40f593eb9dbaa0d990e29db2c2a3f57c62f5d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: 0.5
  problem_key: 34aca901567a3a22
  stem: gait_p0_50
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 3791.20109898763
    torque: 3667.992040573288
    posture: 123.20905841434221
  solve_time_s: 9.198581265998655
  iterations: 38
  sha256:
    gait_p0_50.yaml: 75bb93c69d32b0fc78892217c7313fb97f72b210f7edf0c3e989a5d924644b86
    gait_p0_50.npz: 68f5b2c879e2174c6a7824daa6b26734f35134f1dc63154d268add0bb3ca86e7
    gait_p0_50_fit.npz: cf39eca317e1340291e5bb6180ea4cde6759fa918e09d52a921d1e3b74154aa8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: 0.6
  problem_key: 85382aa14b5feec8
  stem: gait_p0_60
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s
  cost:
    total: 3849.7382687146987
    torque: 3723.7178332999733
    posture: 126.02043541472524
  solve_time_s: 9.935236707999138
  iterations: 34
  sha256:
    gait_p0_60.yaml: 2be28ab5f2699478153882725043bc8a04cead90b2989ad0e914d7af40ce14ac
    gait_p0_60.npz: 2c91f90dce612e832477c88a54760daac1a241f07711559b02a1a44c7ee61dea
    gait_p0_60_fit.npz: 7bbe082a02576bda7570942b495644b8985cb2816d1ded489b6ee564f5501312
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: 0.7
  problem_key: befb0205c6287273
  stem: gait_p0_70
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 3920.0545737814496
    torque: 3791.9955203675604
    posture: 128.0590534138892
  solve_time_s: 5.514060753001104
  iterations: 25
  sha256:
    gait_p0_70.yaml: 9f780d95169bde8c2fecc0de77eef196571835b2e972e157930fefa87f71884b
    gait_p0_70.npz: bcd3403d1e5507192f1ff459afb072219a79675e66552f793b028f2a4bcb3ad7
    gait_p0_70_fit.npz: b44b0c6e230382ca131ec4bf212a6392f81128bc147ddce9d959145a5bf98277
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.7
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: 0.8
  problem_key: 26fb58e7778bc2ad
  stem: gait_p0_80
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.70 m/s
  cost:
    total: 4000.243891255342
    torque: 3870.3341755074784
    posture: 129.9097157478637
  solve_time_s: 8.908797772997787
  iterations: 39
  sha256:
    gait_p0_80.yaml: 90942afc972103c2c0ace72f6e03f3e95093ef17e82eb888fe14355414317da7
    gait_p0_80.npz: 9b133efe43282a2fe2df3542e9c6e5f122200af69e473065199aff4f448bb1fa
    gait_p0_80_fit.npz: 0fb1cfa39c67047bdeeab6f7f4aef7de26cb7ce7e7f725bb1c59408a5afe5d5c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: 0.9
  problem_key: 6fcfc0b739eacf09
  stem: gait_p0_90
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 4090.1451137339805
    torque: 3958.3760719995107
    posture: 131.76904173446954
  solve_time_s: 13.972720282999944
  iterations: 50
  sha256:
    gait_p0_90.yaml: 9e516b491f9cf496c0aba177cac5aebf600b9aa4d542645827c96fe9edc06116
    gait_p0_90.npz: a37bbbd8c0efd25bd9d68344334426e8dfcf437bd0b9bc1adf8170ac4951b5cd
    gait_p0_90_fit.npz: 486e8396e516a306ccb57bc621a0530f0b5e947f4a2aa905e2a830a692b2f3b8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.9
    lateral_speed_mps: 0.0
    step_height_m: 0.0
- speed_mps: 1.0
  problem_key: 8416948256418b64
  stem: gait_p1_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.90 m/s
  cost:
    total: 4189.86047402284
    torque: 4055.930187993491
    posture: 133.93028602934947
  solve_time_s: 3.098224572997424
  iterations: 22
  sha256:
    gait_p1_00.yaml: a2db5305c1a79333d5a9a82252a966929fe95ff1ef50235c0590797cdf344476
    gait_p1_00.npz: d87a6e14935bbda9a14e1b60cbabaf5b42114814d05d0894be6f69a5e48e4511
    gait_p1_00_fit.npz: 45def13583f11dd609f3e7321d84a4c64db284ba8e44146321dd0eb721a60c53
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.0
