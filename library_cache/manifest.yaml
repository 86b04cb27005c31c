format_version: 2
entries:
- speed_mps: -1.0
  problem_key: d0a0119faaca90f1
  stem: gait_m1_00_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4612.376158759111
    torque: 4423.277704273445
    posture: 189.09845448566625
  solve_time_s: 4.830531908999546
  iterations: 14
  sha256:
    gait_m1_00_vy_m0_30_h_m0_10.yaml: 54e0c7529e64fce383df26e4a6e7fdac49e34a94f04c893b4bade3f2befe14a1
    gait_m1_00_vy_m0_30_h_m0_10.npz: 97e47441a664bee22b8e0b2999bd1aa4361e4b0d86f0c73880e8cbde46d057c0
    gait_m1_00_vy_m0_30_h_m0_10_fit.npz: 3839bc31297d5ed28d29d4b8925a5869c0b0f06c41de03cc7becac52a20847ef
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.8
  problem_key: a95620e558fb9d1a
  stem: gait_m0_80_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4477.448111563325
    torque: 4292.92353014779
    posture: 184.5245814155349
  solve_time_s: 15.478571710002143
  iterations: 21
  sha256:
    gait_m0_80_vy_m0_30_h_m0_10.yaml: 8d43422fe534f5684c97696288cd301f15a7972d073b46da8a3ce6867309c0e9
    gait_m0_80_vy_m0_30_h_m0_10.npz: 0a6d1445d03513b117a2b247449f58ee8a25abbfb2304e711ee4d6e22a60628e
    gait_m0_80_vy_m0_30_h_m0_10_fit.npz: 5a0c8670854476f3de45d6cac79bb45c9585bcdffbb375690c526723115a8869
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.6
  problem_key: 4d6dc49d12f659f8
  stem: gait_m0_60_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4393.686034183382
    torque: 4218.122336351655
    posture: 175.56369783172602
  solve_time_s: 4.5493728349974845
  iterations: 16
  sha256:
    gait_m0_60_vy_m0_30_h_m0_10.yaml: b30d796d4b7dcf1b25b1d6f6ae316270cb1e501fdbf0b73040978fbabe58b598
    gait_m0_60_vy_m0_30_h_m0_10.npz: 54ba382d056b4f20736b24061576132d904d84a10da691fad021beeb63210fd1
    gait_m0_60_vy_m0_30_h_m0_10_fit.npz: ce87ca575cf2508fc075a9f56ecad3fb746f1f18cae88db341355eb06f445ff2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.5
  problem_key: 5247f1b91449b779
  stem: gait_m0_50_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s, h -0.05 m
  cost:
    total: 4371.018306978769
    torque: 4206.834667065908
    posture: 164.18363991286049
  solve_time_s: 5.754154399000981
  iterations: 21
  sha256:
    gait_m0_50_vy_m0_30_h_m0_10.yaml: bee9285719876f8ad226f4d62842268ee91725fca8e111e52ce86a9dac501120
    gait_m0_50_vy_m0_30_h_m0_10.npz: 5c8b2c800f4d768ee6e721e773fc537ec4ed85ea32b8bc09a9908f480c9ef6e8
    gait_m0_50_vy_m0_30_h_m0_10_fit.npz: fb10a455c5f9e053e2e40fcf22ef946ec428af725dd2cc901d78f1e27370f689
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:1306
- speed_mps: -0.4
  problem_key: 2bac846504a1ef10
  stem: gait_m0_40_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4422.936243945251
    torque: 4309.903231145858
    posture: 113.03301279939342
  solve_time_s: 16.585262499000237
  iterations: 23
  sha256:
    gait_m0_40_vy_m0_30_h_m0_10.yaml: 784a2a8f603bf2a3aed3c922b4b06249d38d433f8c2d2d1e9be16495fa841191
    gait_m0_40_vy_m0_30_h_m0_10.npz: 4a782d1527ac9def1cc84cb754c33b7ab7462a4df5e912d88fb66859463d30f9
    gait_m0_40_vy_m0_30_h_m0_10_fit.npz: dc549191154b762d8336c5c68bedc40d5a3d82e392b1d78c57079d32476aa86d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.2
  problem_key: ba6cbce5d8952404
  stem: gait_m0_20_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4533.099704613287
    torque: 4418.082444932708
    posture: 115.0172596805782
  solve_time_s: 5.426771689002635
  iterations: 10
  sha256:
    gait_m0_20_vy_m0_30_h_m0_10.yaml: ca27e5ab3ecdad0ffff757ddc672bba9140c58974a3945dfe96af3d4f1097e06
    gait_m0_20_vy_m0_30_h_m0_10.npz: 2c65e371dc1905c5fbe6ce6aa00a9e90535364bb2e103b082eb52439df0ef346
    gait_m0_20_vy_m0_30_h_m0_10_fit.npz: bcff0c69c77d64b3b1d6fe9219548421302185af0a92d0530d65d91f82543c55
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.0
  problem_key: fd1d8eb539f54e6f
  stem: gait_p0_00_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4587.7870800149885
    torque: 4466.679623387951
    posture: 121.10745662703746
  solve_time_s: 5.193509058000927
  iterations: 10
  sha256:
    gait_p0_00_vy_m0_30_h_m0_10.yaml: 811a4a6cf5cbc1e2105a11907359a0def81f68213b8fce7c08b3d554febcc8c0
    gait_p0_00_vy_m0_30_h_m0_10.npz: 17054c2e40aa5e725bc0c2e1ff5b2a44c94995639863e8f87f3df2a05a5ee7da
    gait_p0_00_vy_m0_30_h_m0_10_fit.npz: 44b52ec51ac440b7b23141d99682b9e93c6c55fdb1900e694078da784b89b071
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.2
  problem_key: 74da9e2fdb8f726f
  stem: gait_p0_20_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4587.068119911741
    torque: 4471.78033139839
    posture: 115.2877885133502
  solve_time_s: 2.5704990249942057
  iterations: 10
  sha256:
    gait_p0_20_vy_m0_30_h_m0_10.yaml: b416755437eea9921e968e8c0feff76536128f4cf0c3ca199d5034a31c798020
    gait_p0_20_vy_m0_30_h_m0_10.npz: a6262930b1f2846a514b5f5fe4bb52844c23c2724eafd72df08662f19ecacd6c
    gait_p0_20_vy_m0_30_h_m0_10_fit.npz: 18ef90f829f979fd7d081d9dee040fe57dc05acfd9d1ee3b44c2563f156f3453
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.4
  problem_key: 3760f80fc794d8ac
  stem: gait_p0_40_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4530.911297546987
    torque: 4417.715999295295
    posture: 113.19529825169352
  solve_time_s: 6.157291902003635
  iterations: 20
  sha256:
    gait_p0_40_vy_m0_30_h_m0_10.yaml: fc4eccde9ce0baa13a5dd691cbbb20b4563e55b28cd233b5fbfa01108a9ec962
    gait_p0_40_vy_m0_30_h_m0_10.npz: 4642208d701bf72d1d452c76511511e80e6c135869520b97cbc7db5ee2cd170b
    gait_p0_40_vy_m0_30_h_m0_10_fit.npz: 01b66ca9da6e1728a78cb0807fbd5e81126395bd43d082dbff21a303f9adf31f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.5
  problem_key: 26547c9e7bbcc73d
  stem: gait_p0_50_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s, h -0.05 m
  cost:
    total: 4502.031237194082
    torque: 4335.415881710927
    posture: 166.6153554831541
  solve_time_s: 5.3500109990054625
  iterations: 21
  sha256:
    gait_p0_50_vy_m0_30_h_m0_10.yaml: 6b29b22c4a380cd99d76853c68a6efa6bac32a6d13a26f41a286ccbb0d4998c7
    gait_p0_50_vy_m0_30_h_m0_10.npz: bc8e8f8b3e77633d51035b857f515c9be6eff6c56328cd64abc6086fb1d4f37d
    gait_p0_50_vy_m0_30_h_m0_10_fit.npz: e8f730b4cc2d47f10d3cbe57139661b39610e3d76752a8e3ffa7ef672a6b9a33
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:1306
- speed_mps: 0.6
  problem_key: 871edb578b86cf13
  stem: gait_p0_60_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4551.575615001517
    torque: 4376.490023839164
    posture: 175.08559116235307
  solve_time_s: 4.375968872998783
  iterations: 16
  sha256:
    gait_p0_60_vy_m0_30_h_m0_10.yaml: cca78fb0e9fbb4db26b133f9112a0e56ca35d02e0ed1c27d56c0e66a9fbb16ba
    gait_p0_60_vy_m0_30_h_m0_10.npz: 28d5eb4cb51917aa44f2e435a37d365a9b1be419fb33430b30891bad92b55e4e
    gait_p0_60_vy_m0_30_h_m0_10_fit.npz: 084fe6b55ee63ab2fbcd62470e8e2e4955e496dd781370d2b87542c4465cfd93
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.8
  problem_key: 731e68bbdc9baf88
  stem: gait_p0_80_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4683.42449954012
    torque: 4503.800859182171
    posture: 179.62364035794866
  solve_time_s: 3.7625671650021104
  iterations: 14
  sha256:
    gait_p0_80_vy_m0_30_h_m0_10.yaml: 42d86212e5f3373129f34045235242d126ff24de689b0754c5178896d67b636f
    gait_p0_80_vy_m0_30_h_m0_10.npz: 01610d8588167c858002d41efc53faa25db011a135b8547501000666837fe80f
    gait_p0_80_vy_m0_30_h_m0_10_fit.npz: 0010a4b20e7a1918a78401a6943a8bc3fdb732751168e7b274e17c6c9de9ee6d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 1.0
  problem_key: dcd0bde56cb9e05c
  stem: gait_p1_00_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4847.776721586819
    torque: 4665.561910243459
    posture: 182.2148113433597
  solve_time_s: 2.887378835999698
  iterations: 12
  sha256:
    gait_p1_00_vy_m0_30_h_m0_10.yaml: 5c7318412903b88d4ac7c8cbdeb73f7b3ea1627e1bf03636c5c5edd0cb52a6e5
    gait_p1_00_vy_m0_30_h_m0_10.npz: 52b298af499232ddf16ad8e03318b0279c6411aa8f2710077d524a05943f7d94
    gait_p1_00_vy_m0_30_h_m0_10_fit.npz: 23bc8ca53bb1a062944efd24a739d8afec40fb375afb83fea0f426acb39f874e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -1.0
  problem_key: aa61a4e49f77b142
  stem: gait_m1_00_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4348.500308360544
    torque: 4169.1873021504725
    posture: 179.31300621007176
  solve_time_s: 3.6663015310041374
  iterations: 14
  sha256:
    gait_m1_00_vy_m0_30_h_m0_05.yaml: cde425d8c7df376e03be1cab109a505ee9eba9b22b4da59a32c0460e8fe495c2
    gait_m1_00_vy_m0_30_h_m0_05.npz: 0fb17b80c0ab48a514bcc7223c90f5375cfdf6b054b9e98cc98a0ac47f3c35e2
    gait_m1_00_vy_m0_30_h_m0_05_fit.npz: 956a52fb65023ad9e1a35846336804991839a5697745986f28d5a271da55181b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.8
  problem_key: 88eea887da95412e
  stem: gait_m0_80_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4208.51184246673
    torque: 4033.026294568378
    posture: 175.48554789835157
  solve_time_s: 8.436922934000904
  iterations: 17
  sha256:
    gait_m0_80_vy_m0_30_h_m0_05.yaml: c069700a95990534339b8cce320c0aaa77a03d53304d2bdf8e48133a24711e41
    gait_m0_80_vy_m0_30_h_m0_05.npz: 557dd065191aaea9c1b330648f1b3c3006f4e56093392b67f3e95712b31495a8
    gait_m0_80_vy_m0_30_h_m0_05_fit.npz: 62bfe71a2dd5af96ff00da59a69b5b92b60205937086b7ed2d7f1f1b5fec0e4d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.6
  problem_key: c48aced5206d5075
  stem: gait_m0_60_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4118.677568215716
    torque: 3949.8259114435155
    posture: 168.85165677220033
  solve_time_s: 5.327474170000642
  iterations: 17
  sha256:
    gait_m0_60_vy_m0_30_h_m0_05.yaml: f34113880a778a8a78d081a84e7fb08ba4f0f3ec1f6f562c67294929bdcc83be
    gait_m0_60_vy_m0_30_h_m0_05.npz: ed4d43fe4fd187a45ea516cb1e6e9c2077bcdfd076f6fcd1ef6b2cc7cc4b4bd2
    gait_m0_60_vy_m0_30_h_m0_05_fit.npz: 196a29bf15bc63dac05884f84af7c715468f503e6f57429bcb4e52e88b6352d6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.5
  problem_key: f74553439e6adac1
  stem: gait_m0_50_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s
  cost:
    total: 4092.987519663484
    torque: 3935.17665984392
    posture: 157.8108598195639
  solve_time_s: 7.576769403996877
  iterations: 28
  sha256:
    gait_m0_50_vy_m0_30_h_m0_05.yaml: c026b3b5fbf72bf23932ea19c437a39361b7f0163341a528d5ee97f7817cc5f1
    gait_m0_50_vy_m0_30_h_m0_05.npz: 67f0770e9cc47f071829bbf20859d3c44505382769160787d79e4203965360b8
    gait_m0_50_vy_m0_30_h_m0_05_fit.npz: b7236554c8bcc43377e9f4e44bc562ac3691352eaf73095b37a0dc9927d257a1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:1306
- speed_mps: -0.4
  problem_key: 048c4339c404beb2
  stem: gait_m0_40_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4142.406650473006
    torque: 4035.574104776163
    posture: 106.83254569684391
  solve_time_s: 10.88970261799841
  iterations: 20
  sha256:
    gait_m0_40_vy_m0_30_h_m0_05.yaml: 06c0fbe68c358685c2da05d5edbfc6bf8c50a54162a1c21958ded749704ecfab
    gait_m0_40_vy_m0_30_h_m0_05.npz: 3ec99a8115791a54f2478821ceb99928d9b44acd7ebe4960b8a5baef28d6003a
    gait_m0_40_vy_m0_30_h_m0_05_fit.npz: 7158eab28e8189dff6ba0674d6f984a789c23482d83de968df742ef528002603
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.2
  problem_key: f5a431af03eedac5
  stem: gait_m0_20_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4244.997342921664
    torque: 4136.126991598992
    posture: 108.87035132267197
  solve_time_s: 5.872935861996666
  iterations: 10
  sha256:
    gait_m0_20_vy_m0_30_h_m0_05.yaml: 6559da04c4994e33a85ce2907571903572cef71d554e04569622b9872ec8d148
    gait_m0_20_vy_m0_30_h_m0_05.npz: a48e58d136faca7e36ab0cc3c38ccd077cf085e2c9837063b48c19b5a7989320
    gait_m0_20_vy_m0_30_h_m0_05_fit.npz: 1460c7f963843e1360955b257c82c2da0a4a0bd4495b88aa502db8ef359b37f2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.0
  problem_key: 6b48471debea8787
  stem: gait_p0_00_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4294.207458788848
    torque: 4179.021508901238
    posture: 115.18594988761046
  solve_time_s: 4.797467994998442
  iterations: 10
  sha256:
    gait_p0_00_vy_m0_30_h_m0_05.yaml: 0ede6a0bba4fe66b131d4d992c6813a1e6b9da79a56734d79678b88b12bc9041
    gait_p0_00_vy_m0_30_h_m0_05.npz: f1114a1364c7dc3bf5f3d8991cc6e444c17bdc3887070d87a208426da5e850bf
    gait_p0_00_vy_m0_30_h_m0_05_fit.npz: 66bbf08d8f4c81aac32dd09fba8fdaf9138a1c979315f0cf59109c7d99a8fba4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.2
  problem_key: a275f495a0146b7b
  stem: gait_p0_20_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4290.24823576621
    torque: 4180.0072058743335
    posture: 110.24102989187665
  solve_time_s: 2.4581462599962833
  iterations: 10
  sha256:
    gait_p0_20_vy_m0_30_h_m0_05.yaml: 3517c60a629bd38681cb44152a8a582298a68da906aa44260f9fa733c0b9f8e8
    gait_p0_20_vy_m0_30_h_m0_05.npz: 6312c1df1681fb693063492cbec35cec8c506a58f2af21f6223589a254ff02dd
    gait_p0_20_vy_m0_30_h_m0_05_fit.npz: a5dbca049addc7e04bb36b74a621d5bb03dc42e55da2390fa8cc015f6a37677f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.4
  problem_key: ad81e8e7dd960066
  stem: gait_p0_40_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4232.382988340241
    torque: 4123.0225444441085
    posture: 109.3604438961338
  solve_time_s: 5.041593450005166
  iterations: 19
  sha256:
    gait_p0_40_vy_m0_30_h_m0_05.yaml: 05ffff6b2a129095cde0594b4af2b6e4a21a64d8bb921e49be687df9f5034926
    gait_p0_40_vy_m0_30_h_m0_05.npz: 3fa4a014af76e4708509f8c3a1e3afb9b206b7b61c5111ab6cc70b0d3560551d
    gait_p0_40_vy_m0_30_h_m0_05_fit.npz: 8e40a38d2cb089f93e2bfaedadc27ac66838c72689a4343ab6c43e3d8fb475ed
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.5
  problem_key: 2fde4d21771c5ab7
  stem: gait_p0_50_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s
  cost:
    total: 4202.368119447302
    torque: 4039.4357283690133
    posture: 162.93239107828913
  solve_time_s: 7.312496441001713
  iterations: 29
  sha256:
    gait_p0_50_vy_m0_30_h_m0_05.yaml: d149a3e54718a04f7caffe60c346a57968f2f44d8ff06eb33b5257af6519ff3d
    gait_p0_50_vy_m0_30_h_m0_05.npz: 7e8fc7d729de131f4a64a10db973d6d1ed00119a9f662916bc7fddf6ac666f9a
    gait_p0_50_vy_m0_30_h_m0_05_fit.npz: 342a1086d60c1adb582796ba0c4525dde3959cce5040a0d557315a44987529c0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:1306
- speed_mps: 0.6
  problem_key: 021fdb14aa444108
  stem: gait_p0_60_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4250.201498534166
    torque: 4078.8923998465493
    posture: 171.30909868761637
  solve_time_s: 4.29483297799743
  iterations: 17
  sha256:
    gait_p0_60_vy_m0_30_h_m0_05.yaml: f6a8dea1518664b8824cf5569a799dbab7099082a3a7f4d033dae1ee2f621b95
    gait_p0_60_vy_m0_30_h_m0_05.npz: a45052bba2cf6375221de32fe912d9c8082f07d8c3702a490f4ad0f87ad29149
    gait_p0_60_vy_m0_30_h_m0_05_fit.npz: bb8dc3ee6990d45069019b06de8a0bf59865f87e0f9883dfc77e28c9fa394df6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.8
  problem_key: 8ee88f7dfdf27abc
  stem: gait_p0_80_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4379.660860550264
    torque: 4203.216186196642
    posture: 176.44467435362247
  solve_time_s: 3.6350183069953346
  iterations: 15
  sha256:
    gait_p0_80_vy_m0_30_h_m0_05.yaml: ddb2a98e95590762e7235a275a5c9b905c9a3c11568568c8257b64e49dc2ec5b
    gait_p0_80_vy_m0_30_h_m0_05.npz: 42ed80bbfd0971495c71b671dfdbf36af42da3d2a41b55963f43eb3b2720c80a
    gait_p0_80_vy_m0_30_h_m0_05_fit.npz: 2794024bdd30d058c6bfad01d535e3b10992f8cd5ca7c53c2dafc1fb306562cb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 1.0
  problem_key: bdbf26603c3c1d41
  stem: gait_p1_00_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4542.870709768498
    torque: 4363.339012599814
    posture: 179.53169716868507
  solve_time_s: 4.626585471996805
  iterations: 15
  sha256:
    gait_p1_00_vy_m0_30_h_m0_05.yaml: ff93a7e97e4d5c3359cc6d129545c22adcdef2a7d36e138fe564451372801116
    gait_p1_00_vy_m0_30_h_m0_05.npz: a7ffe95cf4b3df61bb30ed4b824facf040caf1ee8829cecabb57581f41de801a
    gait_p1_00_vy_m0_30_h_m0_05_fit.npz: 3871cef32eab44b1bc80d05db5805d8d84927a13ed4eaf98d05333672d4cbceb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -1.0
  problem_key: d4c6ed0c06868b3b
  stem: gait_m1_00_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.20 m/s
  cost:
    total: 4113.639478335612
    torque: 3942.947080073136
    posture: 170.69239826247622
  solve_time_s: 4.947454064997146
  iterations: 19
  sha256:
    gait_m1_00_vy_m0_30.yaml: de870e9df6c1511cbd0c1d4cee955c9398fbb7bbd76935e77edc196e0465016a
    gait_m1_00_vy_m0_30.npz: 5cf2cea5553da9a5f54cc9b865a33f2fa1851fb561e261e8710e29f6b6cf65f8
    gait_m1_00_vy_m0_30_fit.npz: 08e6ec73dc040804f0878d16adb239f6c7caf2fe95f64fced0f79c5c6cc721ca
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -0.8
  problem_key: 80d9483e46ca1a9c
  stem: gait_m0_80_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.20 m/s
  cost:
    total: 3955.673774116937
    torque: 3786.826115093905
    posture: 168.84765902303164
  solve_time_s: 8.222049773001345
  iterations: 16
  sha256:
    gait_m0_80_vy_m0_30.yaml: ddad050a41e99c00f4315f76f7b5da0f3075c523f6029de88a7cdd4a0b128533
    gait_m0_80_vy_m0_30.npz: 6dcdd56aa5a1911f10352fcc67918d1818541f88d828c230ecea3f8265caffb7
    gait_m0_80_vy_m0_30_fit.npz: db920afce927b77cdfa4aed2e454deb7f03da06eba62d5e0191b16146ac85087
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -0.6
  problem_key: dd5ba3b6d62fba5e
  stem: gait_m0_60_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.20 m/s
  cost:
    total: 3846.88556810484
    torque: 3682.997126382481
    posture: 163.8884417223594
  solve_time_s: 6.219485920999432
  iterations: 15
  sha256:
    gait_m0_60_vy_m0_30.yaml: d66a405d1bdf8934394baebf355c3da40dcb6f72e543ab641c20ce3635cf778c
    gait_m0_60_vy_m0_30.npz: 1f91637d1986ad3b210e514945ab3ba8c53a2e0e3f3b98806a204c23d57a6934
    gait_m0_60_vy_m0_30_fit.npz: 97b37b54b1b92d0f4d3afebc6cdf7a0ee7f833fc7adf819d5b4ca152211d28d6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -0.5
  problem_key: ca22f610368efd86
  stem: gait_m0_50_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.30 m/s
  cost:
    total: 3813.3912001865474
    torque: 3660.730576987098
    posture: 152.66062319944902
  solve_time_s: 4.374408407005831
  iterations: 19
  sha256:
    gait_m0_50_vy_m0_30.yaml: b86e26b13b935ad15827b100351dde4002c9f8a9fa70a3de628333528d89fb21
    gait_m0_50_vy_m0_30.npz: 0e926e57bf7a174d223eacc99728834b4c179bf7e89cfc9ea1adbc841e7cdb3d
    gait_m0_50_vy_m0_30_fit.npz: 674b26c92cc41286de4d228abafc51ff77fb0fee6d853f1989846ff9d111ebff
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:1306
- speed_mps: -0.4
  problem_key: c81b745b4c31c7d8
  stem: gait_m0_40_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.20 m/s
  cost:
    total: 3858.5783291896723
    torque: 3759.0893611546107
    posture: 99.48896803506156
  solve_time_s: 8.322773138002958
  iterations: 19
  sha256:
    gait_m0_40_vy_m0_30.yaml: d937a4b2b986baab92cc3a55051eb8e9a5b2f14e537c4eb723354c422e50aa77
    gait_m0_40_vy_m0_30.npz: 1348dc2e8d96e6d9e52f50ced5b8ca715ab2781cc19a1c072a531e1c910a1b85
    gait_m0_40_vy_m0_30_fit.npz: f55b23288d3b824851b09056134fdd9561dd69f180e0bfe6c2eae445e93624c5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -0.2
  problem_key: 5fbec9459d0d3585
  stem: gait_m0_20_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.20 m/s
  cost:
    total: 3954.0632589887823
    torque: 3854.6723385931946
    posture: 99.39092039558763
  solve_time_s: 8.444040922993736
  iterations: 16
  sha256:
    gait_m0_20_vy_m0_30.yaml: 5dedb22533b5ed7cbe0ed7145ffba06eae8eb70d483ebb232ec98b8037b4c3ae
    gait_m0_20_vy_m0_30.npz: 76e647c18857583b2c8382c65f34b7652fa740e273f5d0aaba30f936e80d0a0e
    gait_m0_20_vy_m0_30_fit.npz: 6748b0db62b47a380efb652971484eab027fe94361fb143ee8069c7f472a9eed
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.0
  problem_key: b718be3e8c5bc741
  stem: gait_p0_00_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.20 m/s
  cost:
    total: 3997.8272040689853
    torque: 3892.8218315239506
    posture: 105.00537254503492
  solve_time_s: 6.261005475003913
  iterations: 14
  sha256:
    gait_p0_00_vy_m0_30.yaml: c10698b9942eddd9fe32cd982a46c824228620cb8c7d7b74d58c00373c83aa9c
    gait_p0_00_vy_m0_30.npz: 916938939e0bd501e6440a447c57bbb6c2a86faa6d8e144170cf244c9e5251fe
    gait_p0_00_vy_m0_30_fit.npz: 57bdd23aa845098dc7b2796f63f877fbe101cc9bc0b2bcab1994d14113341ab1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.2
  problem_key: 38dd792717ed439d
  stem: gait_p0_20_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.20 m/s
  cost:
    total: 3986.3771917893073
    torque: 3886.1910358949654
    posture: 100.18615589434205
  solve_time_s: 3.2897087349992944
  iterations: 14
  sha256:
    gait_p0_20_vy_m0_30.yaml: c48e7278b08f06303262976384090821377036bd41303c64fc5e836dca111216
    gait_p0_20_vy_m0_30.npz: 1c64a51bedc65c22ba2acc84c00165503509e94faf650fe5db276e533549aaa6
    gait_p0_20_vy_m0_30_fit.npz: 3e93d43ce1ed35b713ad88b9ce3076977ae5ffe5102a1b456ebcf16200e319d5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.4
  problem_key: 37b75e938c101a90
  stem: gait_p0_40_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.20 m/s
  cost:
    total: 3921.4060451731602
    torque: 3821.41133516293
    posture: 99.99471001023079
  solve_time_s: 3.9796216750037274
  iterations: 16
  sha256:
    gait_p0_40_vy_m0_30.yaml: 65f41698892cffa589e07550bfaf3d8f7a4671359c72c8049f89080a179db9ec
    gait_p0_40_vy_m0_30.npz: 064d6653ba3730aad3ff6481c3165f38c4d5ae1854cb06e0c882bcc5a54802cb
    gait_p0_40_vy_m0_30_fit.npz: 2c19cd015411eea877c421d8766634e1af13a5e79d5a9adbbdc87d314cef12b0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.5
  problem_key: 04fb52101738f1ff
  stem: gait_p0_50_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.30 m/s
  cost:
    total: 3890.802243583599
    torque: 3737.9747033964727
    posture: 152.8275401871268
  solve_time_s: 3.796342020999873
  iterations: 18
  sha256:
    gait_p0_50_vy_m0_30.yaml: 1c2cd48fae58a33a9672e870a4a852fd9366e347643658a902b09a111095877b
    gait_p0_50_vy_m0_30.npz: a642d89634a17db4e1ac99f7d9b8b0f25b19d546b6fcf79660757abfc8b8d7f7
    gait_p0_50_vy_m0_30_fit.npz: 0a7b3d14d1ff2d99e858dad42259eed39efa5da0b37f481347a47e9662d83c6b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:1306
- speed_mps: 0.6
  problem_key: 06f42f7b17e1a385
  stem: gait_p0_60_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.20 m/s
  cost:
    total: 3940.2527071149552
    torque: 3775.7746365072944
    posture: 164.4780706076604
  solve_time_s: 5.13702866499807
  iterations: 15
  sha256:
    gait_p0_60_vy_m0_30.yaml: b4ee4c9d616ee37e15aa55c7f940d4783808a21d826b23ed8b7d9025997e6ffa
    gait_p0_60_vy_m0_30.npz: 86373828b29699b01a460a1377c9905acb3cc7e6f1e1b188ab40b9cbca8dd319
    gait_p0_60_vy_m0_30_fit.npz: 7dd6d9888ad871dbfd536256c1de9d343c606786e532682239a1e21bdd1f4bb0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.8
  problem_key: ca0a6d7e7ecba66a
  stem: gait_p0_80_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.20 m/s
  cost:
    total: 4082.583776873721
    torque: 3911.5295417912694
    posture: 171.0542350824517
  solve_time_s: 4.113581386001897
  iterations: 17
  sha256:
    gait_p0_80_vy_m0_30.yaml: 8b3ba99e08e4c8c1aae9ef732846fbbcb134ce5c7cb4d9c51a22e2c7a269bc3b
    gait_p0_80_vy_m0_30.npz: 3acd55ec5eb6eee3c63e32f8ea136ceefb6a560bd31e31ec8a546ded1589e1c4
    gait_p0_80_vy_m0_30_fit.npz: baea27d5079c09973b1ad8528cc5ed0a4e3ad3f895e3fab47b7dd77e956aa3ca
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 1.0
  problem_key: f9126f5dd231e6fd
  stem: gait_p1_00_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.20 m/s
  cost:
    total: 4267.587859055779
    torque: 4090.885278284194
    posture: 176.70258077158476
  solve_time_s: 4.955528349004453
  iterations: 18
  sha256:
    gait_p1_00_vy_m0_30.yaml: dd4f9b948c01ea97171c5811cb69c283ea05631132e7c328fb5818c342c19bf8
    gait_p1_00_vy_m0_30.npz: 37ccb3de41465218baba58084ce17e18bb6dbc573b07ae841f67d88d1d4bb312
    gait_p1_00_vy_m0_30_fit.npz: d53638338727792b36977289b359ec9278f9dfc6a5cad130f84150b19aca9692
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -1.0
  problem_key: 552274216df3caf8
  stem: gait_m1_00_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4552.139798110332
    torque: 4380.516459583636
    posture: 171.62333852669684
  solve_time_s: 3.792180816999462
  iterations: 15
  sha256:
    gait_m1_00_vy_m0_30_h_p0_05.yaml: 831e2a764a7b1c4a85ee4386882e3901e6e07ed2a72a04a20347355ffb3b0a2b
    gait_m1_00_vy_m0_30_h_p0_05.npz: e70e8b1aa93202fc9f3686ea7ed7070b32bb6c60c0929aa94442af172b99c3ec
    gait_m1_00_vy_m0_30_h_p0_05_fit.npz: 62dab2ac281e9f130e8c9cd0e3b84723b0f743ead9139e9f75fc80157bca8234
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -0.8
  problem_key: cfdbe954bfe60414
  stem: gait_m0_80_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4400.576284231753
    torque: 4230.111543675126
    posture: 170.4647405566261
  solve_time_s: 12.162553891001153
  iterations: 22
  sha256:
    gait_m0_80_vy_m0_30_h_p0_05.yaml: 4d647fef18190673099fdff10ed44ad932cf19b499b2fa32329e16f2a9e962b4
    gait_m0_80_vy_m0_30_h_p0_05.npz: fb6c6815cdbd9d10f60496395445825c93053d82330ee7776d841cc92b5938a3
    gait_m0_80_vy_m0_30_h_p0_05_fit.npz: 321751984262445ecbe439e692e19603a1741f589589edcb6997d96d71f75904
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -0.6
  problem_key: 2721fbe64c1119b9
  stem: gait_m0_60_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4295.619189709628
    torque: 4129.70770549028
    posture: 165.91148421934741
  solve_time_s: 7.256112598995969
  iterations: 17
  sha256:
    gait_m0_60_vy_m0_30_h_p0_05.yaml: 4d0e180a5307a2243ea45f66280411ff6bcca8ae1bc88d97d2dd56c70d7c80ee
    gait_m0_60_vy_m0_30_h_p0_05.npz: 9c0574e21bbd77c650fcfd2142e488101b6a188400179a15cba83bf4ef91aa7c
    gait_m0_60_vy_m0_30_h_p0_05_fit.npz: 3337d615ebcc57ff49e1c01a3ed570a807cffa45a26fdcf1fc60d9ced9366f5b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -0.5
  problem_key: d6ea9216aa4ea462
  stem: gait_m0_50_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s
  cost:
    total: 4262.366996431476
    torque: 4107.291682976985
    posture: 155.07531345449087
  solve_time_s: 5.316130693994637
  iterations: 22
  sha256:
    gait_m0_50_vy_m0_30_h_p0_05.yaml: caa127b3fb71e30838ea81b7ae4293260bfccbf2e5cf0857bbbd91c15b7d6073
    gait_m0_50_vy_m0_30_h_p0_05.npz: 1fb288e73185db6faaeda1ead47a26367af8055d9e2015bb36f342deb68448dc
    gait_m0_50_vy_m0_30_h_p0_05_fit.npz: ada3fef4d9d3e660b7e66d932f782eba062201568ac2505cd61f9147e50e546f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:1306
- speed_mps: -0.4
  problem_key: c6bf857fc4ee2017
  stem: gait_m0_40_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4298.215038681054
    torque: 4190.789196884635
    posture: 107.42584179641847
  solve_time_s: 10.965552980997018
  iterations: 21
  sha256:
    gait_m0_40_vy_m0_30_h_p0_05.yaml: 5c8a4abc66db489e49c1b9f22fa932f74eeff1de7cfc805d715826d934d7bc26
    gait_m0_40_vy_m0_30_h_p0_05.npz: b06146195229a773ed24ef959680b2cbae1bf7ae4da0f528295608f5ebfa4bfc
    gait_m0_40_vy_m0_30_h_p0_05_fit.npz: 4a16447e910735256a771dec31fbe9d008aad2c806154ddb87511cfb9053f6e0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -0.2
  problem_key: 14dd717bc57af2a4
  stem: gait_m0_20_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4384.247888487722
    torque: 4275.7136296411245
    posture: 108.53425884659691
  solve_time_s: 5.372037441004068
  iterations: 10
  sha256:
    gait_m0_20_vy_m0_30_h_p0_05.yaml: 80aa06a9271254ba7ff4c12d661d14110ac88fbb9a2beb86d4d0394ebcc93328
    gait_m0_20_vy_m0_30_h_p0_05.npz: 8cc9ddd58ed2e7e75943b50c2eb9a3922f768ef99ceb8c691a1695f6e541cf67
    gait_m0_20_vy_m0_30_h_p0_05_fit.npz: bc80b8bd49523b9841ce23183bea1de913b0a53f3944db2fa7c811816f2ec97a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.0
  problem_key: 9235fcb023e36c53
  stem: gait_p0_00_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4423.306508248382
    torque: 4309.110043219669
    posture: 114.1964650287128
  solve_time_s: 3.2876382309987093
  iterations: 9
  sha256:
    gait_p0_00_vy_m0_30_h_p0_05.yaml: d44b84acb9b64f67648b69ce2bad0888b1a44b4036e52665e6cf44c7b12a9f0f
    gait_p0_00_vy_m0_30_h_p0_05.npz: bd1a8d02039d28dd46398258eaf055f4d516be5a8ccda3c2d60776c667d79649
    gait_p0_00_vy_m0_30_h_p0_05_fit.npz: 5dc1c85eeda701be4e52100d819f6f8b4e83852fe19cb4ebede06002180d11ed
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.2
  problem_key: d0b0e2685fef7cd7
  stem: gait_p0_20_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4414.038865191922
    torque: 4304.7203512874985
    posture: 109.3185139044234
  solve_time_s: 2.193076862997259
  iterations: 9
  sha256:
    gait_p0_20_vy_m0_30_h_p0_05.yaml: 0dbaca5f557dc23853d5e1ee0b93a4d7e3186bb295cd1024753de1a730c1e47e
    gait_p0_20_vy_m0_30_h_p0_05.npz: 4c9a229e5c58b8a2032853fa72415df4d629c93592e72c6c78dba703325a4be7
    gait_p0_20_vy_m0_30_h_p0_05_fit.npz: 78108d927eacd848069c45cfcc70387f2ebd5c4518acc84936036f39c944a797
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.4
  problem_key: e6a5f0283f8d90cc
  stem: gait_p0_40_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4356.870455149321
    torque: 4247.4456333941835
    posture: 109.42482175513757
  solve_time_s: 8.911148929000774
  iterations: 20
  sha256:
    gait_p0_40_vy_m0_30_h_p0_05.yaml: 495eda86798b482d33e47bb63259ff2a22cc804563321326a0328ca969bb8f2d
    gait_p0_40_vy_m0_30_h_p0_05.npz: 3fc8f1ec48185e7a84f4fa53d2231c87546c52a837eb2d62db7c2039c7751131
    gait_p0_40_vy_m0_30_h_p0_05_fit.npz: e6c6eab6e45340d8b755f83c6cfa80793f0570f786678fe2f2042537ac2f384e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.5
  problem_key: 96630ed02e8a2678
  stem: gait_p0_50_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s
  cost:
    total: 4335.939045308036
    torque: 4178.04218713709
    posture: 157.8968581709455
  solve_time_s: 7.081840399005159
  iterations: 27
  sha256:
    gait_p0_50_vy_m0_30_h_p0_05.yaml: c1a0d7b89137945df05127d5b5bcc61a6297b069e379252d00d992a42d81f814
    gait_p0_50_vy_m0_30_h_p0_05.npz: bedc9e4689523ee3665d1b899c1e9b48d344eb0f20182c5a18308a7dceed4c35
    gait_p0_50_vy_m0_30_h_p0_05_fit.npz: 6f5219dafb6c3d525aa8b7af67cc41de32c4e1922b9d1063b276612ca0fc9059
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:1306
- speed_mps: 0.6
  problem_key: 992c76febe7d4ad4
  stem: gait_p0_60_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4383.908077224292
    torque: 4214.269254834683
    posture: 169.63882238960895
  solve_time_s: 5.822485058000893
  iterations: 18
  sha256:
    gait_p0_60_vy_m0_30_h_p0_05.yaml: 3a7ba36bacae0e388882811277962ece364a5e0a5f7e7266a1d5eb940578d795
    gait_p0_60_vy_m0_30_h_p0_05.npz: e75b6ac79d6d801459dfdfe2a49b10be712a64a195b0d15e29bb03c0db39aee0
    gait_p0_60_vy_m0_30_h_p0_05_fit.npz: 710fada396ae799df0f68af5a6de8e463ca875b65250d88a3eb67148285c90bc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.8
  problem_key: 62a0606542212d7b
  stem: gait_p0_80_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4519.906773512957
    torque: 4339.951360105941
    posture: 179.9554134070168
  solve_time_s: 5.548249188999762
  iterations: 22
  sha256:
    gait_p0_80_vy_m0_30_h_p0_05.yaml: 1de77fa2288b9d2699c974608fe999c0e1172f8d3d5eb1d9f8bd9db53b5195ef
    gait_p0_80_vy_m0_30_h_p0_05.npz: 45a90c6625f871171d38b95479b7a78fa43cebb20716d9efc3a76137550259d9
    gait_p0_80_vy_m0_30_h_p0_05_fit.npz: 0be3256293ceeedf9b414a5740689b86b29d8ee8daf85f45c4651e6f18cfd4d0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 1.0
  problem_key: 0576183e77810a93
  stem: gait_p1_00_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4698.250666042486
    torque: 4511.741243939972
    posture: 186.5094221025146
  solve_time_s: 4.252081874998112
  iterations: 16
  sha256:
    gait_p1_00_vy_m0_30_h_p0_05.yaml: f1258e3b92190235785cb8166c5b3b2f8506725a04d9ec6b74a3fbb2926a40a8
    gait_p1_00_vy_m0_30_h_p0_05.npz: c2709d557697287378f697ca67785b5bc4a65797c6fdee3dedc2ff4ff7861a49
    gait_p1_00_vy_m0_30_h_p0_05_fit.npz: 6755a36afae5318cd55220c9ddc736d6a82b1ebbe856bae0d4c839273a3a77ad
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -1.0
  problem_key: 9717a6e6f5346c79
  stem: gait_m1_00_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4972.757373418635
    torque: 4799.489101388632
    posture: 173.26827203000272
  solve_time_s: 7.469484453002224
  iterations: 13
  sha256:
    gait_m1_00_vy_m0_30_h_p0_10.yaml: 50853e5832661233c9bf0d8b2b71de8a863c69c2802eeec831d3d2d910886a04
    gait_m1_00_vy_m0_30_h_p0_10.npz: 786623268b4eeae01ef0668d7ea95c3ec2cb366f62a93d20e4f2a4de26fac849
    gait_m1_00_vy_m0_30_h_p0_10_fit.npz: ebedbc6f1b9cf51e82d55ce59eb40803fe50f3fce2f1d63ba602e0af2fa894ac
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -0.8
  problem_key: d6d6f8e358745303
  stem: gait_m0_80_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4824.690508527949
    torque: 4652.769031639946
    posture: 171.92147688800242
  solve_time_s: 5.139197693999449
  iterations: 17
  sha256:
    gait_m0_80_vy_m0_30_h_p0_10.yaml: 1c67d714b2b0ae32d3c0750ac6309d48d85702ed86b43ed2548eace8c4adbc87
    gait_m0_80_vy_m0_30_h_p0_10.npz: 124260dcdb9d749fd6638f756506b45c914f1c211c776612d8ac5f472e911b4f
    gait_m0_80_vy_m0_30_h_p0_10_fit.npz: 8ebb0fd4c669731846cdda1213ce7b2074bb94ad876707870e050c0adaa03a6f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -0.6
  problem_key: a1b939401001f5a5
  stem: gait_m0_60_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4722.8403470209605
    torque: 4556.277443881744
    posture: 166.56290313921642
  solve_time_s: 6.118009183999675
  iterations: 15
  sha256:
    gait_m0_60_vy_m0_30_h_p0_10.yaml: 8e041fbb34e657a3b8b310d034d896f48193401290fd8785c6b820d7c07684c3
    gait_m0_60_vy_m0_30_h_p0_10.npz: b1b09182cfd09b10ad35adad5c4c41eec3d15bffcdb21b04a2fbb2d5db3087d2
    gait_m0_60_vy_m0_30_h_p0_10_fit.npz: 57b018fc86e7269a83716de79ef1f483d8ca5967cd89284717519679461da495
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -0.5
  problem_key: 71fc024766568dcb
  stem: gait_m0_50_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s, h +0.05 m
  cost:
    total: 4690.93156486573
    torque: 4535.583152225534
    posture: 155.34841264019548
  solve_time_s: 4.201896537997527
  iterations: 17
  sha256:
    gait_m0_50_vy_m0_30_h_p0_10.yaml: d65214a36448d47d781c97182869d6025b822db2192301f4611eb9065b465c6d
    gait_m0_50_vy_m0_30_h_p0_10.npz: 292bc47a07426d4066c17b246ecc8fe8166770f073a3a3e2b5cc9131cf5ae13c
    gait_m0_50_vy_m0_30_h_p0_10_fit.npz: a82f3cff6d9f612a95e969c4c647a82272b83ae117cf01a39a03470eb3f4009c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:1306
- speed_mps: -0.4
  problem_key: d64e7efcd3c1f6ec
  stem: gait_m0_40_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4721.995936400421
    torque: 4609.914719678224
    posture: 112.08121672219686
  solve_time_s: 8.547407163998287
  iterations: 18
  sha256:
    gait_m0_40_vy_m0_30_h_p0_10.yaml: b82aa8f0394e7d571f762d0644a36b2961dd56f8c69822517f3df8d1c4c81494
    gait_m0_40_vy_m0_30_h_p0_10.npz: bc64dafd9425660e927ace23bccdac77f937b6ca7d81f0c27199956227ba435b
    gait_m0_40_vy_m0_30_h_p0_10_fit.npz: 79eedb23ae3af475908b64c125ad5a4084836b518632e0f7a65cc676b0241c8f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -0.2
  problem_key: 3c6f5a8ec076d5eb
  stem: gait_m0_20_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4808.24679853252
    torque: 4694.157058581242
    posture: 114.08973995127667
  solve_time_s: 3.9536279129970353
  iterations: 10
  sha256:
    gait_m0_20_vy_m0_30_h_p0_10.yaml: 72ed41222bd261187939f6eb94317731443ca638cb9e83e522da1bc9b59ab3ff
    gait_m0_20_vy_m0_30_h_p0_10.npz: 5c5fae41860115d3ae77e23f9b4986762a8e4be32c4fc2e89f542ea2db6c049a
    gait_m0_20_vy_m0_30_h_p0_10_fit.npz: 4f06e82c606b90a5ba3706b189ceca1b7fb202484a0e8488ec6676efabaaa9f2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.0
  problem_key: 8f72cbc33ec0f8e8
  stem: gait_p0_00_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4848.669242931825
    torque: 4728.26650773489
    posture: 120.40273519693524
  solve_time_s: 2.363612002998707
  iterations: 10
  sha256:
    gait_p0_00_vy_m0_30_h_p0_10.yaml: 20c7666fc1ebf33950074f67451f4fbe1a92b71d6940ceac36e6f95e159ceee1
    gait_p0_00_vy_m0_30_h_p0_10.npz: 0007d1862e72599945ae97430ea0efae3b5eaaf37e8f5d289176845473c3f6e7
    gait_p0_00_vy_m0_30_h_p0_10_fit.npz: 3172e3f32c2d7bbd9cedd72212ed8df026e69a1874712969809d63e667e3433a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.2
  problem_key: 51af55b2cbdabbcf
  stem: gait_p0_20_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4839.936073900371
    torque: 4723.9057555601485
    posture: 116.03031834022289
  solve_time_s: 3.784116611997888
  iterations: 10
  sha256:
    gait_p0_20_vy_m0_30_h_p0_10.yaml: 4f9ab9cee8a3ded99da4aba849a1f935d390a8f973997838a0c3a1a1fe5ed253
    gait_p0_20_vy_m0_30_h_p0_10.npz: 595d4ca8d18abe6595c78bd742f79988a35bf3bb1b2a1876808e2aeece9ac3bd
    gait_p0_20_vy_m0_30_h_p0_10_fit.npz: 14e20de4531d7441e5be44cd6a8266ad71d7a75efa00b3ee72b9a7c0a39515e9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.4
  problem_key: efecc32abe2ea939
  stem: gait_p0_40_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4783.913693473396
    torque: 4667.042227934013
    posture: 116.87146553938379
  solve_time_s: 5.58383861999755
  iterations: 19
  sha256:
    gait_p0_40_vy_m0_30_h_p0_10.yaml: 16aaad8cc628cf8b5229439c8e0939b037575b5ee6653c8907b3588c70181c34
    gait_p0_40_vy_m0_30_h_p0_10.npz: 270f682cfc869a8b32b93079583d1bb4c45f558839344003579bf3cb40de7e99
    gait_p0_40_vy_m0_30_h_p0_10_fit.npz: 1e458089b2d885133ca23369c31591f3e37a07ea012fcb1b0df7bb4369a4d330
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.5
  problem_key: 948735be884670d5
  stem: gait_p0_50_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s, h +0.05 m
  cost:
    total: 4769.631348773324
    torque: 4608.365010615467
    posture: 161.26633815785658
  solve_time_s: 5.891420701002062
  iterations: 17
  sha256:
    gait_p0_50_vy_m0_30_h_p0_10.yaml: 658ca8514780087ea5b3cce4c86c83dcc26ca1b2252d0293cc1ed9e822cea126
    gait_p0_50_vy_m0_30_h_p0_10.npz: 7fe1d96db53c584d2aed4982af74fc7257c74f45f133749e662334888b1f3b9b
    gait_p0_50_vy_m0_30_h_p0_10_fit.npz: 6c661d7a729e9f31a8f3d1617231bdf47d585a257fc037bdd10ac0a10b5ffe58
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:1306
- speed_mps: 0.6
  problem_key: f5e2abcdd4ea2961
  stem: gait_p0_60_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4816.360504758696
    torque: 4642.901933232535
    posture: 173.45857152616082
  solve_time_s: 6.3856972720022895
  iterations: 17
  sha256:
    gait_p0_60_vy_m0_30_h_p0_10.yaml: 4d502bacbdc48d4d61950192e4c473d37daa96dcfa74a76502ba8dd560bec8b4
    gait_p0_60_vy_m0_30_h_p0_10.npz: 54aafbeceda8d35c9c62252cc8e8accb4b64818989aa78e571df1e834dc38490
    gait_p0_60_vy_m0_30_h_p0_10_fit.npz: f975c664a5caa98ef2964823e59225b6e7fb6ed622b575ec1bf7099437288d80
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.8
  problem_key: 9df122824c88d490
  stem: gait_p0_80_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4950.050579058569
    torque: 4764.867752625807
    posture: 185.182826432762
  solve_time_s: 4.2778870340043795
  iterations: 18
  sha256:
    gait_p0_80_vy_m0_30_h_p0_10.yaml: 7b31b33dcb3db97f6e774be4217273426c4df0885706cd61078abb6d5cb59f9c
    gait_p0_80_vy_m0_30_h_p0_10.npz: 99362884e4d3f14cf9ec5bbd4e5b6b40e2b780d1ba667efd2c668ff64647f820
    gait_p0_80_vy_m0_30_h_p0_10_fit.npz: 985e98917814799a31ce28a84d064fcf7954c96fe2322fbde59277c7887e93fa
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 1.0
  problem_key: 07d3bff14e6534d0
  stem: gait_p1_00_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 5125.9243971469
    torque: 4931.252698459839
    posture: 194.67169868706168
  solve_time_s: 4.535600703995442
  iterations: 19
  sha256:
    gait_p1_00_vy_m0_30_h_p0_10.yaml: 9008f23ea960025be551d9d836cd18b00bf7ea3eb68b055f9a296b73f300269d
    gait_p1_00_vy_m0_30_h_p0_10.npz: 9b2653f9e436f421d8877d7d653bc2cb732469dbbe9090fa838a140b17716e30
    gait_p1_00_vy_m0_30_h_p0_10_fit.npz: 52411d8d9d2a789bfaaa91bf0208b1085e731385d21dd37fdfb0d4221da757da
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -1.0
  problem_key: e506209baac1d166
  stem: gait_m1_00_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4562.965235710504
    torque: 4398.321464665223
    posture: 164.64377104528202
  solve_time_s: 3.395126071998675
  iterations: 14
  sha256:
    gait_m1_00_vy_m0_20_h_m0_10.yaml: f41d958708ce000d8c7958b93bc05a24e49723e986f03519009df0acfbbb3894
    gait_m1_00_vy_m0_20_h_m0_10.npz: 149db652587024f8e16ab3dc99b46854fbe6e8e1137aa0dc9febaa3464a4de69
    gait_m1_00_vy_m0_20_h_m0_10_fit.npz: 2e13cc82688e721cce9e3c9bd6a8702b2ade747100cff90b915a6fcd99658532
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.8
  problem_key: 0a2a4e9e4c4a3ca3
  stem: gait_m0_80_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4426.414100386766
    torque: 4265.270564804892
    posture: 161.14353558187298
  solve_time_s: 9.66326307199779
  iterations: 15
  sha256:
    gait_m0_80_vy_m0_20_h_m0_10.yaml: 8b74df704fca3d076e05e8c381ea5263b329600bd35fc48174545a9e599452ad
    gait_m0_80_vy_m0_20_h_m0_10.npz: 2a3e0f41be440592114e43cf6d036555e7d23b13e12a4fb255be7b7dcfe66c88
    gait_m0_80_vy_m0_20_h_m0_10_fit.npz: 7628dcec2842960d5bdc88759c481b2a3ccd0ef3434a8d2f2f33aa0fadf9b228
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.6
  problem_key: da8aaf9f625542ae
  stem: gait_m0_60_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4338.847608144697
    torque: 4182.6846305225845
    posture: 156.162977622112
  solve_time_s: 4.145591553999111
  iterations: 15
  sha256:
    gait_m0_60_vy_m0_20_h_m0_10.yaml: adbeea3d461bea3ec402507b444db4479d421ad502ed129fe0e2a790170fb642
    gait_m0_60_vy_m0_20_h_m0_10.npz: 08f5a387fbf5fe816085de560d166cb50f28a66b479694e596cc9f88e014f5e4
    gait_m0_60_vy_m0_20_h_m0_10_fit.npz: 89ba013a31d1a8dfd9bd41a3ba48ab847b2a6d8626739d95a1cfd3b09d0c7da3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.4
  problem_key: cea817db2749f3e0
  stem: gait_m0_40_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4320.168872665588
    torque: 4216.507509967736
    posture: 103.66136269785129
  solve_time_s: 6.084679412997502
  iterations: 14
  sha256:
    gait_m0_40_vy_m0_20_h_m0_10.yaml: da8f2b907dba0efd212f85f3aed16dc0559290065037bd6e7a79ecdf5853480e
    gait_m0_40_vy_m0_20_h_m0_10.npz: 5163d8501539b9cea50b2330963255de48c72a977b243fafa7e1649bfe0003f4
    gait_m0_40_vy_m0_20_h_m0_10_fit.npz: 05f4361b43edfadfbeb3ed63efb22d474748a305636dd871cc5235aacd869c97
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.2
  problem_key: 4e7fcff211aa012f
  stem: gait_m0_20_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4394.722483024489
    torque: 4309.893312399019
    posture: 84.82917062546998
  solve_time_s: 3.923536674999923
  iterations: 10
  sha256:
    gait_m0_20_vy_m0_20_h_m0_10.yaml: ad8155cf9c9019aaee19e611666f719ded0c3b60698a62b4da50c52061edd693
    gait_m0_20_vy_m0_20_h_m0_10.npz: 10cf4c35e74952bae3c954b81f1c821898d7ddd76b1cfff6580f2eb3725205e2
    gait_m0_20_vy_m0_20_h_m0_10_fit.npz: 7e248cd4fb545cbdd19352fe93c343fba3f5fd3bc0c606a559efc122881fb52f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.0
  problem_key: ab3b587bca690337
  stem: gait_p0_00_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4440.374484363121
    torque: 4354.982148454187
    posture: 85.39233590893363
  solve_time_s: 4.938891796002281
  iterations: 10
  sha256:
    gait_p0_00_vy_m0_20_h_m0_10.yaml: 18eee6e0be25ff1b371e3509887ecd5b652817e9d44c4fb48fceeae3536da8fd
    gait_p0_00_vy_m0_20_h_m0_10.npz: 550af1c4d39d2546e2ba0793294c5b68ddf0b62d63ec8366727dd3af1a2987d8
    gait_p0_00_vy_m0_20_h_m0_10_fit.npz: 2aef28367e46b0902caf22d78861fbc4ea1af415c482823765f7d9b7514187fd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.2
  problem_key: 43bcfe35515aea08
  stem: gait_p0_20_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4449.388626629969
    torque: 4363.977940686136
    posture: 85.41068594383262
  solve_time_s: 2.7670926810023957
  iterations: 11
  sha256:
    gait_p0_20_vy_m0_20_h_m0_10.yaml: 68f2417bb34ccaae46caa0599249959f710bd882a91943bf1ae9d5b17b0e01eb
    gait_p0_20_vy_m0_20_h_m0_10.npz: 1e868d0bcca33d157f0f907201a96bf1e64b5e074ed6faa9c9fb637e378894c9
    gait_p0_20_vy_m0_20_h_m0_10_fit.npz: bdfa23760851b7f03d0ab4a6c02df628120c7d95257dbbffe10e88f49ffd924a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.4
  problem_key: 8cae5a488a39adc2
  stem: gait_p0_40_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4429.669875482286
    torque: 4325.600454362054
    posture: 104.0694211202325
  solve_time_s: 3.9452848640066804
  iterations: 15
  sha256:
    gait_p0_40_vy_m0_20_h_m0_10.yaml: 9db5c49201b862db88fad8c04ab1a7fb7076059e3afcf0b6d76a482e1fa4dc1c
    gait_p0_40_vy_m0_20_h_m0_10.npz: e6bfc14fe7906f822c68bdc8e97b1da91fd9c86c01b229933a3012e41fb16bcb
    gait_p0_40_vy_m0_20_h_m0_10_fit.npz: fd3b6e688a2eb873360d12ebcb3342699f06cda2836d9b57f2d11db7e0df8499
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.6
  problem_key: d9a7b32f3c6639e2
  stem: gait_p0_60_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4500.544954315229
    torque: 4347.3159966126
    posture: 153.22895770262818
  solve_time_s: 4.015525164999417
  iterations: 16
  sha256:
    gait_p0_60_vy_m0_20_h_m0_10.yaml: 9e0e07554357bb31f0eec238d3e44f61ab44b0b889441ab9b018704b117f3fbd
    gait_p0_60_vy_m0_20_h_m0_10.npz: 9b87c8a8363125ea780d48ac755e620bfed290c4480fd719b9b8df1a3d0ec925
    gait_p0_60_vy_m0_20_h_m0_10_fit.npz: 1fb01df120505e8c564a0dfe2311d4faabb11416053892a4f0fdfbdea903155b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.8
  problem_key: 4beb4fc58a31ba35
  stem: gait_p0_80_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4635.764757433086
    torque: 4479.227800106177
    posture: 156.53695732690932
  solve_time_s: 5.543274989002384
  iterations: 14
  sha256:
    gait_p0_80_vy_m0_20_h_m0_10.yaml: cd1b505ecc7e86faf474087e6d98febd3057480d985ff8a5f361e25d24621327
    gait_p0_80_vy_m0_20_h_m0_10.npz: 0ec9034b44e6401a8b4e546b4f091eb54ad93855357eaae43caa9b4a7b24c097
    gait_p0_80_vy_m0_20_h_m0_10_fit.npz: e8fa562d60eff35a01a4481c2de14d192476a7643a4603bc88decfad913e5306
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 1.0
  problem_key: ee544a9bea7b2b01
  stem: gait_p1_00_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4801.770625687574
    torque: 4643.332522963424
    posture: 158.43810272415007
  solve_time_s: 3.009630697997636
  iterations: 13
  sha256:
    gait_p1_00_vy_m0_20_h_m0_10.yaml: b8c6caf613707dcc5db8819a3501d435ea010e53fea690fe5747c8fa7ac26d27
    gait_p1_00_vy_m0_20_h_m0_10.npz: fb70d16aadeaf047c24ab8f621bcd52e33ed3d85d31fa665c52e29a9db2d2df9
    gait_p1_00_vy_m0_20_h_m0_10_fit.npz: b62a1a5135b6703e4b3f813a33ef32d3f8383cfe3cbed048dd17d883b2fa778e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -1.0
  problem_key: 3d40d0619a28a9a4
  stem: gait_m1_00_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4300.184403313506
    torque: 4144.016953051129
    posture: 156.1674502623763
  solve_time_s: 4.066913087001012
  iterations: 14
  sha256:
    gait_m1_00_vy_m0_20_h_m0_05.yaml: 32d1043615476fb17611346415b161891acb28ecf763e6eab1f320b52a92e1c9
    gait_m1_00_vy_m0_20_h_m0_05.npz: 6b7428fc01e13f13bb8758a99b6076f356a19cb6d4a7dc48f4f83dc089b2affe
    gait_m1_00_vy_m0_20_h_m0_05_fit.npz: 6de2ab1f12cba3640508b0e8f11b322764ec112d20245c5485a975e3ea2d9193
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.8
  problem_key: 9d12c3f3ab470b55
  stem: gait_m0_80_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4158.590811425649
    torque: 4005.4337572048576
    posture: 153.15705422079174
  solve_time_s: 8.709029229001317
  iterations: 16
  sha256:
    gait_m0_80_vy_m0_20_h_m0_05.yaml: aff2f90e913e46b3f98b71411166337e3c36de6440bfe566b914e77db6db42e9
    gait_m0_80_vy_m0_20_h_m0_05.npz: ffb6b4f1c63b38cad65ac54846491bd56b70fe0eedd623e3c744c188c966cb2e
    gait_m0_80_vy_m0_20_h_m0_05_fit.npz: 66d2a3da09cb094efa0da6eecaa439c6c552135f81f25ed2d572a7284590e346
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.6
  problem_key: c08d4e44b197fad9
  stem: gait_m0_60_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4064.76032168695
    torque: 3915.896495107176
    posture: 148.86382657977387
  solve_time_s: 4.569756675999088
  iterations: 15
  sha256:
    gait_m0_60_vy_m0_20_h_m0_05.yaml: 6278c37ed23f0a11f23c266a67c5fd47ff3e3cb95ec7c14cfe0e65bec4453c8e
    gait_m0_60_vy_m0_20_h_m0_05.npz: e577c90a717ab008a5a96793ffda0d5b6c4b5d7910c69171847938d209f29933
    gait_m0_60_vy_m0_20_h_m0_05_fit.npz: 6942379becabcb5c9ac08caa74fe51107c7ad3ca1022ec198110f0d49f6202af
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.4
  problem_key: af40ac657f3bb6af
  stem: gait_m0_40_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4040.7732195409735
    torque: 3942.4080908696983
    posture: 98.36512867127539
  solve_time_s: 9.542824189993553
  iterations: 15
  sha256:
    gait_m0_40_vy_m0_20_h_m0_05.yaml: 57f95e5c782c1e3b2024d8865fe2ba219e500de814bcb288a6c09b311bf5712d
    gait_m0_40_vy_m0_20_h_m0_05.npz: 277851508993d093c9e6d907f5ebf9226cce9e81aee80d38d2fb3d6d20361c55
    gait_m0_40_vy_m0_20_h_m0_05_fit.npz: 59f9add7857181c1a6a344e0f0ab15152051c7e32e7739b42d99fc2d201fbd15
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.2
  problem_key: 9b25c3267636134a
  stem: gait_m0_20_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4108.860473735702
    torque: 4028.4272432532
    posture: 80.4332304825022
  solve_time_s: 5.119457929999044
  iterations: 10
  sha256:
    gait_m0_20_vy_m0_20_h_m0_05.yaml: 177861f24056955c4aec1b892a47f117b6995897c2b4509644adf8d73f5c76dc
    gait_m0_20_vy_m0_20_h_m0_05.npz: 00e94e6e8b2ba8661c45a55c53e4f0f66ac37c00725954a576d7c95537db412c
    gait_m0_20_vy_m0_20_h_m0_05_fit.npz: afa3823ea48f68011e7d6a279fdc4231a808f6739a860ea9a5d9231b8033ffcc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.0
  problem_key: 425271dca96df7e9
  stem: gait_p0_00_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4149.220381587599
    torque: 4067.8177420479233
    posture: 81.40263953967596
  solve_time_s: 4.6646276929968735
  iterations: 10
  sha256:
    gait_p0_00_vy_m0_20_h_m0_05.yaml: b4a2e23a8e64f76885ae72e22fc53f88c4e609bbdb9e088bc00ba967e060cd3e
    gait_p0_00_vy_m0_20_h_m0_05.npz: 46de865397cc3befdfae283f4a44d95064c641a8ebab02a6a3617e522cac0e32
    gait_p0_00_vy_m0_20_h_m0_05_fit.npz: db251591c1c09eca8c2c7aa54c6f59d3722214c3c9bf9787902de42c32ff3e42
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.2
  problem_key: 3a93081329f6b21d
  stem: gait_p0_20_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4154.424458482286
    torque: 4072.3732258289397
    posture: 82.05123265334674
  solve_time_s: 4.044746642997779
  iterations: 16
  sha256:
    gait_p0_20_vy_m0_20_h_m0_05.yaml: 815539edc212b2eb9ae456c754117d435b59133146378f697884a31b66d88d73
    gait_p0_20_vy_m0_20_h_m0_05.npz: f37c76b073d0591324a61925057ebd08bde2eaf2bfe06ed603a9913b8df97bfc
    gait_p0_20_vy_m0_20_h_m0_05_fit.npz: 5584a377d878f42bba2c18ce67b1449c54a4f70071a4cf098d6b4f1f4f334a31
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.4
  problem_key: 21e92cf734777f35
  stem: gait_p0_40_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4131.539632738907
    torque: 4030.4129302125566
    posture: 101.12670252635002
  solve_time_s: 3.7787359499998274
  iterations: 16
  sha256:
    gait_p0_40_vy_m0_20_h_m0_05.yaml: 90d448b9fc70f543c52320e8a03a9854ff2e34170b930478c88a82a3c8c81b22
    gait_p0_40_vy_m0_20_h_m0_05.npz: ca97ea9c98aa77d564de3d1d25515d816382ff8b0fbc64bede40cf8a19aceaf7
    gait_p0_40_vy_m0_20_h_m0_05_fit.npz: ad87dd0df1e118fab888f4100f0374830087ebc4326f98d33ca3eaa3dd58652d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.6
  problem_key: 9edaee1c825c46e5
  stem: gait_p0_60_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4198.632329934103
    torque: 4048.0967394440313
    posture: 150.53559049007123
  solve_time_s: 3.55453667799884
  iterations: 15
  sha256:
    gait_p0_60_vy_m0_20_h_m0_05.yaml: 228bfed8b77c340343543b03f79783c9847545d7b049ed4fe149c9f35527c10d
    gait_p0_60_vy_m0_20_h_m0_05.npz: 93209687670a5444c7b791b5017b3f55559b5122cd6a453fdee8a21f884aa98b
    gait_p0_60_vy_m0_20_h_m0_05_fit.npz: 1e6debd3072110d01ee42edbddb1e26f673e7542cfbac80264af056d7b868b2f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.8
  problem_key: 8b87b514ed549fa8
  stem: gait_p0_80_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4331.727895910787
    torque: 4177.23858248428
    posture: 154.48931342650698
  solve_time_s: 4.794140514000901
  iterations: 18
  sha256:
    gait_p0_80_vy_m0_20_h_m0_05.yaml: d30cc3e5e3480a5412a2295f5822446fe26b9a7cc392b55b582ee7e3a84fa584
    gait_p0_80_vy_m0_20_h_m0_05.npz: 115e0050763afdb801284fd4e0c6e10b7bf5e7e0db90f631fc74f2f2e6440a10
    gait_p0_80_vy_m0_20_h_m0_05_fit.npz: dbc373661db3913073f94eb6887178ba5ea319d63dd917458134025c938402bb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 1.0
  problem_key: 45f697ed629d247f
  stem: gait_p1_00_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4496.836020355224
    torque: 4339.933633025052
    posture: 156.9023873301722
  solve_time_s: 3.0831414429994766
  iterations: 12
  sha256:
    gait_p1_00_vy_m0_20_h_m0_05.yaml: 15a1f50dc03041cc8832f6146fc8e64a894a008042f973c4e5f81e5cdc6ee7ba
    gait_p1_00_vy_m0_20_h_m0_05.npz: 799f0eb92eec849a2afa18a5c5ed2263021360788bb6072221526448aa4b6488
    gait_p1_00_vy_m0_20_h_m0_05_fit.npz: c937149c4901ad564b16ca0d6468c4b16311b3ec3a242806712d076d8f4fc01b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -1.0
  problem_key: 16a1844187a4f593
  stem: gait_m1_00_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.10 m/s
  cost:
    total: 4066.21320433272
    torque: 3917.3945959151233
    posture: 148.81860841759664
  solve_time_s: 4.298098490995471
  iterations: 15
  sha256:
    gait_m1_00_vy_m0_20.yaml: b165ef31fda69f5628ae202e8ebc1abbb1a6c8e3db35c0e535dd220c65a378a1
    gait_m1_00_vy_m0_20.npz: db36c1436de0616394bb5b9987c8f2e59ff530aa617847e1dc12b16f79bc9235
    gait_m1_00_vy_m0_20_fit.npz: b248fbe9bf4d8ee24b125b94c20b37066c83f9b086a37df8c5af24dd3323c7c5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -0.8
  problem_key: 5e3be8b7fbeeb867
  stem: gait_m0_80_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.10 m/s
  cost:
    total: 3907.1966811134125
    torque: 3759.163181511997
    posture: 148.03349960141512
  solve_time_s: 11.09773982600018
  iterations: 15
  sha256:
    gait_m0_80_vy_m0_20.yaml: 7103dd39e6fedb1697ee76f631bf12234a65e4151e4c6d9a8da7efebeab0a41a
    gait_m0_80_vy_m0_20.npz: 774e37c6b1ba94ac0d911faff34025d52c4d1565e406a10f6112f3fba10b8807
    gait_m0_80_vy_m0_20_fit.npz: 4909827f44afe71b417a78e1a1de0aa215f938bdbf08e5ee4c6a0b860cbef973
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -0.6
  problem_key: 0e5ea9245fc85302
  stem: gait_m0_60_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.10 m/s
  cost:
    total: 3794.35021069698
    torque: 3650.019307640796
    posture: 144.33090305618427
  solve_time_s: 4.4189161239992245
  iterations: 16
  sha256:
    gait_m0_60_vy_m0_20.yaml: 7bbc1856e434e159a19c36554ad7fa4d3205dfa6fcdb0f41913114822410f568
    gait_m0_60_vy_m0_20.npz: 82aac5a748533d1037aae58b1b7baa646519ae3a79d708698a5f2b89a45b6ba7
    gait_m0_60_vy_m0_20_fit.npz: 330725b09cb103296af07a204cb23f5303aac62fb81bf4c9c6490947f7b0404b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -0.5
  problem_key: 279c2d4ba1c1db26
  stem: gait_m0_50_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.20 m/s
  cost:
    total: 3755.9396160739643
    torque: 3618.5251722212274
    posture: 137.41444385273653
  solve_time_s: 4.423932142002741
  iterations: 20
  sha256:
    gait_m0_50_vy_m0_20.yaml: 94c5f819807cad7fa7073b88cf3657adec01109fca36824d17988e03629d326d
    gait_m0_50_vy_m0_20.npz: 312a6c05e08fec32afcf2fb10e1deb553e67f658dd9a155848b0667a8dca20cd
    gait_m0_50_vy_m0_20_fit.npz: fb2edf9abf29e272399c4f0c4a585bd1efcb97edb5cc345a79a5e87f5b6a3935
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:1183
- speed_mps: -0.4
  problem_key: 279db26a5bfd5425
  stem: gait_m0_40_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.10 m/s
  cost:
    total: 3758.891461407855
    torque: 3666.9917642426735
    posture: 91.89969716518172
  solve_time_s: 6.9613359040013165
  iterations: 15
  sha256:
    gait_m0_40_vy_m0_20.yaml: 834a91ac591a417780dbb96da43826ebc1b964b9de90f30c7a1c21f8176345a9
    gait_m0_40_vy_m0_20.npz: fb1c7542feb754101b86c472bb784253e4a3216ccea353185b5548a12494cb6b
    gait_m0_40_vy_m0_20_fit.npz: c0f83b4c251a702101a627c034e408d6b5bc8683042ec4de87f999d95fdf7fe8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -0.2
  problem_key: b361f4cf618912c7
  stem: gait_m0_20_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.10 m/s
  cost:
    total: 3820.114088261883
    torque: 3748.0016562453948
    posture: 72.11243201648773
  solve_time_s: 10.392782538001484
  iterations: 17
  sha256:
    gait_m0_20_vy_m0_20.yaml: c9eabd1c31de8b471407bee2ebeeb78cd32c1f17cfd454d6cdc16627edae4a5b
    gait_m0_20_vy_m0_20.npz: 82f8ce505c51e530afb73c60eadd006d69a786da34e979fd940247d1202cebb3
    gait_m0_20_vy_m0_20_fit.npz: 7c3ec7c67b181dcdc9f5dee6efe4c7dc1a9aee4a6278e6d60ed6fb20eb23fd91
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.0
  problem_key: 78efb42d3b6cfb31
  stem: gait_p0_00_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.10 m/s
  cost:
    total: 3854.5387757126823
    torque: 3782.303468062646
    posture: 72.23530765003632
  solve_time_s: 7.206997631001286
  iterations: 15
  sha256:
    gait_p0_00_vy_m0_20.yaml: 6adcb4569b0dbb17cb374bc682846f365cba4ac14fe5a8f6b815261c3247cfb0
    gait_p0_00_vy_m0_20.npz: fea84544e105c6838d42eb3a4ed290fb4a00a3b14aa2b1903f6a18c2cd2e4737
    gait_p0_00_vy_m0_20_fit.npz: fb90af534b6a37f598c741e04e341d3cce2969ad2259ed1d7a5983ab578b2212
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.2
  problem_key: be3c91b501bbba16
  stem: gait_p0_20_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.10 m/s
  cost:
    total: 3851.5206776925124
    torque: 3778.717531940716
    posture: 72.80314575179645
  solve_time_s: 5.208684811004787
  iterations: 16
  sha256:
    gait_p0_20_vy_m0_20.yaml: 4e59cb1c797f0dae7401f2ed378c360384451df0ccbeac332f7850d2b120e570
    gait_p0_20_vy_m0_20.npz: 8c2bcd4267b97d45213e79653155353c1b88ae3df7dd8b6dbda0bcb2f755834f
    gait_p0_20_vy_m0_20_fit.npz: 9148dfef20744f16019e7868d9da0ef849b20838950d226760494b2da934acb5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.4
  problem_key: 274c6e752b03820b
  stem: gait_p0_40_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.10 m/s
  cost:
    total: 3820.2597245651505
    torque: 3728.756269445927
    posture: 91.5034551192233
  solve_time_s: 6.135677632999432
  iterations: 18
  sha256:
    gait_p0_40_vy_m0_20.yaml: f575ae9e2d551f4543c3795fd1f96cbfa520271b8b9c1c7c0d2371d2f5fe4e80
    gait_p0_40_vy_m0_20.npz: c98cfd4fe9f082c5589a9b9304d642e8c9f3ce1c4d7c8466f55ae23efea0f1f7
    gait_p0_40_vy_m0_20_fit.npz: 02e1c2386c511ad7bf452dbb9926164914a05c0543b37299e7f344e0b7e0e39b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.5
  problem_key: 5f3b9f1c39471e53
  stem: gait_p0_50_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.20 m/s
  cost:
    total: 3832.4106728748598
    torque: 3695.3291574779496
    posture: 137.0815153969099
  solve_time_s: 5.139504079001199
  iterations: 20
  sha256:
    gait_p0_50_vy_m0_20.yaml: 837e88dc6b13cd982b6c25afa4b2d2bbffb4bdda6d4de205d25dc173756146c4
    gait_p0_50_vy_m0_20.npz: df22a6032da2f9931e169327bb422711d8b22e3c4b8fef1b295f7a282ca532d0
    gait_p0_50_vy_m0_20_fit.npz: 85f15c63b45dece305da41d7b726724578075b177914fd1303fea2ba74185be8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:1183
- speed_mps: 0.6
  problem_key: b9707755e9a88cda
  stem: gait_p0_60_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.10 m/s
  cost:
    total: 3886.623410990579
    torque: 3742.742742731143
    posture: 143.88066825943565
  solve_time_s: 5.336359394997999
  iterations: 16
  sha256:
    gait_p0_60_vy_m0_20.yaml: 67a9b71a41ae534ed9f6e6b81cf1e8dc115c45236b17c0851e89e30512f05bf3
    gait_p0_60_vy_m0_20.npz: 09972ae68bddf36d6491a978815eac76a36a026a7985460e27908adb474d14ea
    gait_p0_60_vy_m0_20_fit.npz: f4779713f85bd28b5505d53291ad139d3c7a1fe8aaad5314a36bcd14f65c4433
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.8
  problem_key: a837af2c3daa6f4e
  stem: gait_p0_80_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.10 m/s
  cost:
    total: 4032.820012679338
    torque: 3883.5373523170238
    posture: 149.28266036231415
  solve_time_s: 3.466852400000789
  iterations: 14
  sha256:
    gait_p0_80_vy_m0_20.yaml: eaf83f242b428a5d10161d73c2369c828bfdcc071136c742744006df2cba1334
    gait_p0_80_vy_m0_20.npz: 9313d4839ae8472a4414bc770a67d4c6f186b2d692018100a07262d4ea13e921
    gait_p0_80_vy_m0_20_fit.npz: 3d7e356701bb94a3c2006a9c5beefe4b8522c5ff1b7d5ac1f511b9b81cc61d1b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 1.0
  problem_key: 8fa213c834938c39
  stem: gait_p1_00_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.10 m/s
  cost:
    total: 4219.699627790923
    torque: 4065.662633572693
    posture: 154.03699421823006
  solve_time_s: 4.755992805999995
  iterations: 13
  sha256:
    gait_p1_00_vy_m0_20.yaml: c185cacf24e765b482a011cb3842abd4073dc1cbded53c05daf32b5f1be85c0f
    gait_p1_00_vy_m0_20.npz: 4eac722e7b533bec8e53373c32eecd61bbc53f34c11aa1eacd7dbcc9371b316b
    gait_p1_00_vy_m0_20_fit.npz: fa3a802c42446cc6bb677e163539a5faedc35341b2a28bf0235bc1598469e091
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -1.0
  problem_key: 71f91101a48bcdbe
  stem: gait_m1_00_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4505.257201062073
    torque: 4356.344727621459
    posture: 148.9124734406144
  solve_time_s: 3.753880622003635
  iterations: 14
  sha256:
    gait_m1_00_vy_m0_20_h_p0_05.yaml: f1a08c69b0833749e3e9be61700c527ecdf2d66a641ea149f69d0788c4012f90
    gait_m1_00_vy_m0_20_h_p0_05.npz: 46bc7b2b59f6b424f93ad4588f73d8915886284d409d556d05bb274aa0f1d789
    gait_m1_00_vy_m0_20_h_p0_05_fit.npz: 6bc7204af8a1061a02d3da3c385d1cd5a5824caa604f8a5b54a9644833a2cd6d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -0.8
  problem_key: 8d0799608757100d
  stem: gait_m0_80_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4351.785529552784
    torque: 4203.315926904919
    posture: 148.46960264786563
  solve_time_s: 8.879527309996774
  iterations: 14
  sha256:
    gait_m0_80_vy_m0_20_h_p0_05.yaml: c79785c208eec181f956595773dbb7e1069f62bf6675b9928c7bc74ac60195e2
    gait_m0_80_vy_m0_20_h_p0_05.npz: e96e5944fa1422eab7ea552bae159d2cd86c66f65b99d593e031e017844f2d13
    gait_m0_80_vy_m0_20_h_p0_05_fit.npz: 533dc751b79f5a23648823af5e5a8363f03dd757e5cae7aa1e7c5b346244c683
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -0.6
  problem_key: e0ce19e306cad968
  stem: gait_m0_60_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4242.555700129729
    torque: 4097.085987801134
    posture: 145.46971232859525
  solve_time_s: 6.228848963000928
  iterations: 15
  sha256:
    gait_m0_60_vy_m0_20_h_p0_05.yaml: f6d4e16e5685ab01d0326d8ca205c9c209ed8d172c3d07ae86476abd86d3d783
    gait_m0_60_vy_m0_20_h_p0_05.npz: 4b347917d203bcd7081c70d3dab62cce77eed6dc1c9dca385f6c921dc115efe4
    gait_m0_60_vy_m0_20_h_p0_05_fit.npz: 4176921bcba056fc0fbb113e0e3f203922b183898c0bf4a73fb08ad070d69e47
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -0.4
  problem_key: 86358c4560fe01ea
  stem: gait_m0_40_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4199.44484068396
    torque: 4099.882183564378
    posture: 99.56265711958241
  solve_time_s: 8.34117129399965
  iterations: 16
  sha256:
    gait_m0_40_vy_m0_20_h_p0_05.yaml: 714990b11bfa71156a9cbab9d7422f48a23e8480b05502e57525aa4417900007
    gait_m0_40_vy_m0_20_h_p0_05.npz: f85150dc5362080006629cf986f20e7d8fb46222a69416a4b7a2ded1b6cccae9
    gait_m0_40_vy_m0_20_h_p0_05_fit.npz: 84b3418f1ca5fa9fe258345cfc3b20fd2ee9f1020f462446bb9b44c5be0957da
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -0.2
  problem_key: 674b8c10b1d8b7ac
  stem: gait_m0_20_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4250.325146197466
    torque: 4169.44516996538
    posture: 80.87997623208605
  solve_time_s: 4.641123699999298
  iterations: 11
  sha256:
    gait_m0_20_vy_m0_20_h_p0_05.yaml: 234266d4629de4da14b78a0f9597a4c194743d4840b2b156b0283fe3f62ba1ba
    gait_m0_20_vy_m0_20_h_p0_05.npz: ab066991da3f410d0e6e59d5c66754849b364a14f55665db3dbca0d1728a49e7
    gait_m0_20_vy_m0_20_h_p0_05_fit.npz: 006685c810c2cf384cfeafe23a0d87b52bcb25d8bb16a28ab23e943d84d46bb2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.0
  problem_key: 3f25c4e019c0a673
  stem: gait_p0_00_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4279.8645237625005
    torque: 4198.850492690766
    posture: 81.01403107173363
  solve_time_s: 3.4877044999957434
  iterations: 9
  sha256:
    gait_p0_00_vy_m0_20_h_p0_05.yaml: 0f3c229fd5cd73ac7242bb9d34c7b4296d655cfca4655fefd92d573a913c4c94
    gait_p0_00_vy_m0_20_h_p0_05.npz: e78ecd7397193f917de2c01b4f135e41db46e41f749ef565ede11a394ad2a575
    gait_p0_00_vy_m0_20_h_p0_05_fit.npz: 873bb7aee24bda66bcaa3e19ba5652a18314cccc8e7001f872b0e7f0bcbb912a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.2
  problem_key: 573a3ab538f88b3b
  stem: gait_p0_20_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4278.991570370443
    torque: 4197.5576381394
    posture: 81.43393223104202
  solve_time_s: 2.7237874189959257
  iterations: 11
  sha256:
    gait_p0_20_vy_m0_20_h_p0_05.yaml: a567031ce2b0dc816216d1a0e1e0105bc43c98a9cfe0c92acf4ca9e835290c4e
    gait_p0_20_vy_m0_20_h_p0_05.npz: 74423af43170b78b92d37a62aa8e802e3a73ae2da794b3b8d793263d89cf0a23
    gait_p0_20_vy_m0_20_h_p0_05_fit.npz: e1a099312b136fac6d960b4aaeae483e1d135bdf05d7e08fab5855735c65437a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.4
  problem_key: 423e8820e34e11fc
  stem: gait_p0_40_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4256.019054628217
    torque: 4154.834283882892
    posture: 101.18477074532589
  solve_time_s: 3.7924630560009973
  iterations: 15
  sha256:
    gait_p0_40_vy_m0_20_h_p0_05.yaml: 31eb107066c9007fae002de71003e8d0d3ae33804ac8e7de9f4d1fd6a45a5b33
    gait_p0_40_vy_m0_20_h_p0_05.npz: a4c97b72c109d808c159d708f58b0df8878a7a9d2ad4cd4f88a69a30dba108fd
    gait_p0_40_vy_m0_20_h_p0_05_fit.npz: 3dff168f7f9b954f2e16a50a5c72006bbea3262872cc4d796dd191fcec14d740
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.6
  problem_key: 717d749c1b1ce8ff
  stem: gait_p0_60_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4327.917220017314
    torque: 4177.113074417302
    posture: 150.80414560001248
  solve_time_s: 5.9382152179969125
  iterations: 17
  sha256:
    gait_p0_60_vy_m0_20_h_p0_05.yaml: ad3fffe1681c92935711070f09d2e7adea151a385ce735eadd8702ecac6a601a
    gait_p0_60_vy_m0_20_h_p0_05.npz: 8487445516c4d2f00fca2c218b920284921ef33a47d1d342f8a6851f1c23aa38
    gait_p0_60_vy_m0_20_h_p0_05_fit.npz: 219f94304aff04178519160037c6306d0f39371ec1ba9a877fcd00ab47df900a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.8
  problem_key: e473aacf514241c5
  stem: gait_p0_80_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4468.119711462297
    torque: 4311.064511095545
    posture: 157.05520036675318
  solve_time_s: 3.7836109639974893
  iterations: 14
  sha256:
    gait_p0_80_vy_m0_20_h_p0_05.yaml: 29b2d6ccf0b6f21bbb41fe9fab9ca6ed5607d2bc42b269a2d0534c36b6741b96
    gait_p0_80_vy_m0_20_h_p0_05.npz: 8f2e9696c8978e7773fabf23042f6f487b50f61c99f17cbf6225b8362b4fb7b5
    gait_p0_80_vy_m0_20_h_p0_05_fit.npz: 92c672aa0bc2a2eb107f47ceb324411ccffedfcd2d56c7ee8131e0cfc85d1154
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 1.0
  problem_key: 2f9ab97e23d10c0c
  stem: gait_p1_00_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4648.658129476741
    torque: 4486.207473173834
    posture: 162.4506563029074
  solve_time_s: 4.316818692997913
  iterations: 15
  sha256:
    gait_p1_00_vy_m0_20_h_p0_05.yaml: cba1497f990fa6fa98d87dcedf103d5ef9bec3f8789f8d406a74670f50525438
    gait_p1_00_vy_m0_20_h_p0_05.npz: 6043e616f5bfcfdcd0a8ad99c05f1a20903432a1893353ea5f93042949e8f983
    gait_p1_00_vy_m0_20_h_p0_05_fit.npz: 789ccaafbf5c160701ff5f369746daab01781d9ad50003e7b7e0c2cd11f59fc4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -1.0
  problem_key: b2d8f8c1abac2c7f
  stem: gait_m1_00_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4924.765495077208
    torque: 4775.6796433127465
    posture: 149.085851764461
  solve_time_s: 6.645091985999898
  iterations: 13
  sha256:
    gait_m1_00_vy_m0_20_h_p0_10.yaml: 4b89b175c06df495edcae743093233a12e317e6a8714b469dba30a59946d7ef5
    gait_m1_00_vy_m0_20_h_p0_10.npz: c8172778edf9398de3224b830fa296ff0b4b13a1e8c42ad718198f7f3681feb7
    gait_m1_00_vy_m0_20_h_p0_10_fit.npz: 5a113f6522f061131d4cdf75541a1d915098e95e8ba0d345ec70588869fa9186
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -0.8
  problem_key: 44dfd94f64e7f25e
  stem: gait_m0_80_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4775.125760353221
    torque: 4626.430596286125
    posture: 148.69516406709633
  solve_time_s: 5.58085176700115
  iterations: 14
  sha256:
    gait_m0_80_vy_m0_20_h_p0_10.yaml: a7eefbb6e925c7b833ab547b23a31d15e0958eb4b1c7a9fd400cce0b70cd8794
    gait_m0_80_vy_m0_20_h_p0_10.npz: 5232f9c66a16c37f67d20fdffa00925ad7dc97605a9ffbe1411b9d00fecf2a41
    gait_m0_80_vy_m0_20_h_p0_10_fit.npz: df72ef09c7941a13102e14e10b4bf8ad00e8b73043267a7fdefe77a7713bbe17
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -0.6
  problem_key: c77e08732e3a4d50
  stem: gait_m0_60_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4668.9520866777
    torque: 4522.65911066234
    posture: 146.29297601535998
  solve_time_s: 6.0778871630027425
  iterations: 15
  sha256:
    gait_m0_60_vy_m0_20_h_p0_10.yaml: 6db7f36d00f93c0caf07189af838c382afbcecd27f71d7921d96ca7dfc8ceb03
    gait_m0_60_vy_m0_20_h_p0_10.npz: ebe606109878f889ef92c9e0b441bb72a695965248fdd091fd9ee60a69d6b594
    gait_m0_60_vy_m0_20_h_p0_10_fit.npz: 29f4836e620ba46a6e49ace69073a18280622b353702b332c5ab25d32b6f755a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -0.4
  problem_key: ab78e24a99423945
  stem: gait_m0_40_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4624.301860258313
    torque: 4520.820859109241
    posture: 103.4810011490734
  solve_time_s: 8.592907564001507
  iterations: 15
  sha256:
    gait_m0_40_vy_m0_20_h_p0_10.yaml: e390122a953d44d01ec50d6520858c68466a17e280a5b04ec0d0920d864abf28
    gait_m0_40_vy_m0_20_h_p0_10.npz: 76312cc492d224509f812d296ad8a823e8c26b43a4bb6b0ddd584b6521499051
    gait_m0_40_vy_m0_20_h_p0_10_fit.npz: b42ca455911d212ecdd6d13f67eae36925cefbfbbc05cb2a615c4008952a8d6f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -0.2
  problem_key: 3ce9fca7909a0aa5
  stem: gait_m0_20_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4674.01892944405
    torque: 4588.9518146980845
    posture: 85.06711474596536
  solve_time_s: 4.660823539001285
  iterations: 10
  sha256:
    gait_m0_20_vy_m0_20_h_p0_10.yaml: 0224d1142fb9c12b625e645d0902ae783268802cb02c7dbccbffe21ea562dbb7
    gait_m0_20_vy_m0_20_h_p0_10.npz: 9ada180109030e8743a19d83d1140d15475664f7ee7cfc870e0c2314bf0208c0
    gait_m0_20_vy_m0_20_h_p0_10_fit.npz: 5746e87cae17ded1255fadab3a620cc71faf6670054fa5b4df7ecddec85f6968
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.0
  problem_key: a1fcc684e5d3b157
  stem: gait_p0_00_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4704.4152593919225
    torque: 4618.769872451814
    posture: 85.6453869401092
  solve_time_s: 4.310740262000763
  iterations: 12
  sha256:
    gait_p0_00_vy_m0_20_h_p0_10.yaml: 12a9b8568989d988a805251364852570b8f93333beaf18200c8d820ae656839c
    gait_p0_00_vy_m0_20_h_p0_10.npz: 66d428b6e914cd42db567aa66023f7b0bdd52756bb2409adaf990b24669fdd74
    gait_p0_00_vy_m0_20_h_p0_10_fit.npz: 7ad7aacb48f493319939673c03f3440502f3b71e3cfc04431b320764e57495f2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.2
  problem_key: 6cd0ede632b03bf7
  stem: gait_p0_20_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4704.260440653722
    torque: 4617.549073113641
    posture: 86.71136754008151
  solve_time_s: 3.61155070199311
  iterations: 10
  sha256:
    gait_p0_20_vy_m0_20_h_p0_10.yaml: 66ae789b05017453bda7c9ade3a2c955d1264d76e7af2b19d06887cc246ce84a
    gait_p0_20_vy_m0_20_h_p0_10.npz: 33dca045a637266fa5e32b7422ff3a13dc1ad022c1decbe027cd39404de7d27a
    gait_p0_20_vy_m0_20_h_p0_10_fit.npz: 3fde84ab133e2f05483826891becbff445b8462897b8deda46b6a21f30dc914f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.4
  problem_key: 70572ac7effd22d0
  stem: gait_p0_40_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4683.44826574378
    torque: 4575.5480681075405
    posture: 107.90019763624073
  solve_time_s: 3.7288304179965053
  iterations: 16
  sha256:
    gait_p0_40_vy_m0_20_h_p0_10.yaml: 22508c7e470312b6d19192187a56261dada59b4e898474913b32ca3d40723709
    gait_p0_40_vy_m0_20_h_p0_10.npz: 19ffaa0d8be2e9c8e29013d83061532a3bed0916fedd907baf1e710affa8c2f5
    gait_p0_40_vy_m0_20_h_p0_10_fit.npz: c592704bda3a7df710151dba55f07bf11b0628cd4facf321a8089f521a0ac5ff
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.6
  problem_key: bcb9ecd9ef565275
  stem: gait_p0_60_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4758.12393570175
    torque: 4603.224615153372
    posture: 154.89932054837823
  solve_time_s: 5.4178712150023784
  iterations: 20
  sha256:
    gait_p0_60_vy_m0_20_h_p0_10.yaml: 74e05422b760ba9c81994eb48cdae416b9cd931e703eb6bcd218e0ff706fc270
    gait_p0_60_vy_m0_20_h_p0_10.npz: 7ce18f56b141248e11d18d9c4081bda5e18ff4d15debe63dda42a6c30cdfd791
    gait_p0_60_vy_m0_20_h_p0_10_fit.npz: 37315b0abafd332d637cf32c4cefdef7ab994e810145bde7056c1f678ef8b0d8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.8
  problem_key: e0259b1b9e8cbd68
  stem: gait_p0_80_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4896.032396079017
    torque: 4731.600912281965
    posture: 164.43148379705235
  solve_time_s: 8.261836136000056
  iterations: 31
  sha256:
    gait_p0_80_vy_m0_20_h_p0_10.yaml: dcdbe32877bac092326196bed666070b3b8600ca61a5a35b6d1ba972d9ec8241
    gait_p0_80_vy_m0_20_h_p0_10.npz: bcbe894cb18fff0277e33f14fb8d261f5e13925baee95a6c62d3e0bd9ac6b677
    gait_p0_80_vy_m0_20_h_p0_10_fit.npz: 0821c21df60568f6c8088a50d35b9e76b8a9021267b0dd471bbd808f53163e15
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 1.0
  problem_key: c513c79712f33bb5
  stem: gait_p1_00_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 5074.086285892035
    torque: 4903.427165994781
    posture: 170.65911989725402
  solve_time_s: 3.7601400619969354
  iterations: 14
  sha256:
    gait_p1_00_vy_m0_20_h_p0_10.yaml: 6731cc7ff2f0d4df7e8b10a99804f70b6ae10fc9bc37a1161a4ce7da32fc4624
    gait_p1_00_vy_m0_20_h_p0_10.npz: 51fa2962dd0e813fe910651ac5acd8fda2bdc6dfca10c1ce3298af699f5f92d5
    gait_p1_00_vy_m0_20_h_p0_10_fit.npz: fbb9790dfa05c57d78e37246f0c83b1a4c4f3048ebbfb4f8411a2ee99888fa0b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -1.0
  problem_key: dde15b6dda501418
  stem: gait_m1_00_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h -0.10 m
  cost:
    total: 4533.35477631688
    torque: 4383.3421242932045
    posture: 150.01265202367523
  solve_time_s: 3.19400209000014
  iterations: 13
  sha256:
    gait_m1_00_vy_m0_10_h_m0_10.yaml: 3a37fdcc18a03ab35a992c9cf11404cb65a8f711c0bb59a12052cc3b5163a4f8
    gait_m1_00_vy_m0_10_h_m0_10.npz: 5a0d7573bd37ea6ee0ace31cac16cdbb2b1af93eb150d83fc340ee3e0a73009f
    gait_m1_00_vy_m0_10_h_m0_10_fit.npz: 2e8f03838f20c55f0f624b099c862e3287feafc5216071b1a536262c5712551e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.8
  problem_key: b98de180f563b168
  stem: gait_m0_80_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h -0.10 m
  cost:
    total: 4395.670521278327
    torque: 4248.447093287206
    posture: 147.2234279911212
  solve_time_s: 9.124823910999112
  iterations: 12
  sha256:
    gait_m0_80_vy_m0_10_h_m0_10.yaml: 8cf1d76d3518b966339f9a47951e761531b71c17b64e726135e40e03843cfb9b
    gait_m0_80_vy_m0_10_h_m0_10.npz: 3f40fdf3978dc8c23fa1450bdc75d4fc7d5b7a8c1a005bfa5cd4f6997033bb3d
    gait_m0_80_vy_m0_10_h_m0_10_fit.npz: 8dc5d0e54caa8963b2d28fac5f5a1ea6c692e11f95b74d3b142517bb79b398bf
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.6
  problem_key: 0bbd58599c692dac
  stem: gait_m0_60_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h -0.10 m
  cost:
    total: 4305.322931151757
    torque: 4161.442548806991
    posture: 143.88038234476682
  solve_time_s: 3.5902448010019725
  iterations: 14
  sha256:
    gait_m0_60_vy_m0_10_h_m0_10.yaml: c5dea7a0824c99a79fd5261c320878b49f70a1c0f41fe6ad5afe7d1feac59f21
    gait_m0_60_vy_m0_10_h_m0_10.npz: e182850aeadea3009712305fb31f019eedf64a46d47989bc3ca0e33a713b950f
    gait_m0_60_vy_m0_10_h_m0_10_fit.npz: ea3a5f4bbd836eb99dd720c7e3642d0bee29fd3c3952fb4670449ebe292fa452
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.4
  problem_key: b01fe1cacc271e18
  stem: gait_m0_40_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h -0.10 m
  cost:
    total: 4258.3167140339665
    torque: 4141.114654920035
    posture: 117.20205911393099
  solve_time_s: 4.917230118000589
  iterations: 17
  sha256:
    gait_m0_40_vy_m0_10_h_m0_10.yaml: 5b2561b3168c0035faafb57aedc44adf080c3072118b6edc4d7f61793f71df26
    gait_m0_40_vy_m0_10_h_m0_10.npz: 6418d529f960a17863d8efa45167b5355133796688fd5f22286fd0ead2e55d1c
    gait_m0_40_vy_m0_10_h_m0_10_fit.npz: bb8adeb260d86cf51e35fdb05e56f852531f1986fb1c013ec6a44d7fa9ea9d6c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.2
  problem_key: d18423c01305f7c3
  stem: gait_m0_20_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h -0.10 m
  cost:
    total: 4298.309821680168
    torque: 4219.947030051146
    posture: 78.36279162902176
  solve_time_s: 6.029750157998933
  iterations: 14
  sha256:
    gait_m0_20_vy_m0_10_h_m0_10.yaml: e76717681adf6bb493cddf791d44d9b943914ebd9d993576498c2e82142e9609
    gait_m0_20_vy_m0_10_h_m0_10.npz: 780e7bee81c1323a8c89980bb43e77b6b38c9889fb75423363942d03c35f63b1
    gait_m0_20_vy_m0_10_h_m0_10_fit.npz: ed607e77e42232885bec018eb0059c72b70b18e1b6534beafc11d35d14895b2d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.0
  problem_key: 5c93d7302d4873c4
  stem: gait_p0_00_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h -0.10 m
  cost:
    total: 4335.254870968201
    torque: 4261.7779998384285
    posture: 73.47687112977272
  solve_time_s: 6.349400937004248
  iterations: 13
  sha256:
    gait_p0_00_vy_m0_10_h_m0_10.yaml: 8c28e9c8289845abae63d4ac2582c7e71cdef0b57e87043fc262830339ec7c11
    gait_p0_00_vy_m0_10_h_m0_10.npz: ab9b472c4064b6a5aece1e2b9b2d1ee9255a1369de61a20b3a35d333c6a09af4
    gait_p0_00_vy_m0_10_h_m0_10_fit.npz: bb8fe90e6d34e2300452bf81cb8cce8d76513850cb218df2d74625d86b0a778b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.2
  problem_key: adc355015cd7fea0
  stem: gait_p0_20_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h -0.10 m
  cost:
    total: 4353.436923070426
    torque: 4274.292025114601
    posture: 79.1448979558257
  solve_time_s: 3.7282158360030735
  iterations: 15
  sha256:
    gait_p0_20_vy_m0_10_h_m0_10.yaml: 2521e8cb26fec9ae453d2dd6530446519a0eaf79c27fbc4e8372f56388f9d23e
    gait_p0_20_vy_m0_10_h_m0_10.npz: 09767f6f3a590934fffc5d20dee7019a6272765845271dff1e45a598188383de
    gait_p0_20_vy_m0_10_h_m0_10_fit.npz: 8930353ea389fbc603e82224470ea76c23ef871bfaf4cc1b435277df8c0cb7ca
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.4
  problem_key: abb0da8a0559a835
  stem: gait_p0_40_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h -0.10 m
  cost:
    total: 4369.18002756685
    torque: 4251.96957190533
    posture: 117.21045566152068
  solve_time_s: 5.203098763995513
  iterations: 18
  sha256:
    gait_p0_40_vy_m0_10_h_m0_10.yaml: 1eb1057115c17eafbf717bb36b33324484adeec10b2bc2a219c12c1d7f90020a
    gait_p0_40_vy_m0_10_h_m0_10.npz: e30c5d8ea2ef833f3287938276cf2a959972383a103f3e4fe5652110f9bd11ac
    gait_p0_40_vy_m0_10_h_m0_10_fit.npz: 709b98523fb7311bdb7436c79de3eced3b4389305c483a4f9a710f28fd0c8b5f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.6
  problem_key: a5b06c1f860a539d
  stem: gait_p0_60_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h -0.10 m
  cost:
    total: 4469.716959929612
    torque: 4329.174256482287
    posture: 140.5427034473255
  solve_time_s: 4.382424510993587
  iterations: 17
  sha256:
    gait_p0_60_vy_m0_10_h_m0_10.yaml: 914661e0a586150b07369703b6b2f61bd28917e3a24e04722010fbaa4527ef9e
    gait_p0_60_vy_m0_10_h_m0_10.npz: e2c45a8dec7088cd50fed7a2865118a6bc0ff71f6d8e336a712f3eab86951138
    gait_p0_60_vy_m0_10_h_m0_10_fit.npz: c57ffbbfc7913d8353f6f0a92133eddd44d9b7ce02a4b2aa67351928488da497
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.8
  problem_key: 94ab10cef575ba06
  stem: gait_p0_80_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h -0.10 m
  cost:
    total: 4607.1119831768665
    torque: 4464.329764477172
    posture: 142.78221869969482
  solve_time_s: 3.0541031999964616
  iterations: 12
  sha256:
    gait_p0_80_vy_m0_10_h_m0_10.yaml: ac40647b9975d988fbc1b278f8bb36886b68251a596b8e142fa05d96b692c828
    gait_p0_80_vy_m0_10_h_m0_10.npz: 4d5aa225de1df68ef7831fd678a72481e716ae15c55a75d4d16ecdc0f042a11b
    gait_p0_80_vy_m0_10_h_m0_10_fit.npz: db881756e7862186dff70c73159392664030806a14c94295899bcf5fa47377f8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 1.0
  problem_key: f1481bf0891991c0
  stem: gait_p1_00_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h -0.10 m
  cost:
    total: 4774.17330512674
    torque: 4629.907614069722
    posture: 144.26569105701844
  solve_time_s: 3.0912714910009527
  iterations: 13
  sha256:
    gait_p1_00_vy_m0_10_h_m0_10.yaml: 5d14908831349d030e44dd096364d6dd73b1b1f7652ca7e82fa353be16a0b7a2
    gait_p1_00_vy_m0_10_h_m0_10.npz: c5fda126f07fd5175b108fbfc2d6619f9045c489ec2869428981de72e39b98eb
    gait_p1_00_vy_m0_10_h_m0_10_fit.npz: a6de3d488f5ca2a76d4edbf22dbe4dc4a9a4ec2a36f7d342a18482340956c4ac
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -1.0
  problem_key: e4ebd1e362759b07
  stem: gait_m1_00_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h -0.05 m
  cost:
    total: 4271.262427480129
    torque: 4128.936360375303
    posture: 142.3260671048264
  solve_time_s: 4.688008005003212
  iterations: 14
  sha256:
    gait_m1_00_vy_m0_10_h_m0_05.yaml: 35ef8fe481acee8b9aaf1707c0507c47041d33daf2c5999183a3239ff0d70a0c
    gait_m1_00_vy_m0_10_h_m0_05.npz: 223ec22a6c8a9aad62b7034f21ed3218cb138f111d2d8e68d1fedc928ab5a880
    gait_m1_00_vy_m0_10_h_m0_05_fit.npz: 6b168d4831bc36c456d1304a575382d978aac671bcda4be410091b20fa76e1a7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.8
  problem_key: a0bb0099ac8a8927
  stem: gait_m0_80_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h -0.05 m
  cost:
    total: 4128.497234225124
    torque: 3988.5345331560575
    posture: 139.9627010690668
  solve_time_s: 9.300530370994238
  iterations: 13
  sha256:
    gait_m0_80_vy_m0_10_h_m0_05.yaml: 496f9be84c45859aadda206f4bab665ffe738064b649ae7d4490b98a0b1cee66
    gait_m0_80_vy_m0_10_h_m0_05.npz: a27d04256c6991927fd7c13a271778c68610b65f148cc31effd45fec0ee9794c
    gait_m0_80_vy_m0_10_h_m0_05_fit.npz: 3caec6f72549a658e8c5982c08db1e7ac0859d537a18f7c2a1fef85a587d7100
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.6
  problem_key: 7c6743e45dccba65
  stem: gait_m0_60_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h -0.05 m
  cost:
    total: 4031.9113290679306
    torque: 3894.759412928721
    posture: 137.15191613920945
  solve_time_s: 4.131168332001835
  iterations: 15
  sha256:
    gait_m0_60_vy_m0_10_h_m0_05.yaml: 0f87fb439af566aa864954011d7f00b7e27282096de6db0606fabee80b992c3a
    gait_m0_60_vy_m0_10_h_m0_05.npz: 34d45e45ea09a7da7a101fb17a21a2d65613ec4479cf02f2691f20d48194e551
    gait_m0_60_vy_m0_10_h_m0_05_fit.npz: 77ca5a3a2cd256cb193632116d298b2e2172b24bc193d42e7377cd90928e30ad
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.4
  problem_key: ec31552f5b32d94d
  stem: gait_m0_40_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h -0.05 m
  cost:
    total: 3978.9172820935637
    torque: 3867.206644762344
    posture: 111.7106373312198
  solve_time_s: 11.048188699998718
  iterations: 17
  sha256:
    gait_m0_40_vy_m0_10_h_m0_05.yaml: 7c418eb955fb606cd3a2cc9ef36f85f6d177256f1a4416bba74e148398c2f2f7
    gait_m0_40_vy_m0_10_h_m0_05.npz: 3e483ba8dfcecb7686a83a85c9d56a40345d32c242b3663de00b1f7244d6b5b4
    gait_m0_40_vy_m0_10_h_m0_05_fit.npz: 989c2078c3277355745fb27b4de21bdbf6c944b765dffa57c3a955b08136cc50
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.2
  problem_key: 3922ee8ee6f7225f
  stem: gait_m0_20_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h -0.05 m
  cost:
    total: 4013.4134662426113
    torque: 3938.7786792568177
    posture: 74.63478698579377
  solve_time_s: 7.958383479002805
  iterations: 14
  sha256:
    gait_m0_20_vy_m0_10_h_m0_05.yaml: e7a6ed215d64e36fbf4b4a8052d8f79c7d146a366117293b1209d8653bc6c623
    gait_m0_20_vy_m0_10_h_m0_05.npz: e3017ceabf0951fc901ee5835e414fb67d85a949be60f36697d6c0a0ce6d9bd8
    gait_m0_20_vy_m0_10_h_m0_05_fit.npz: 5120b04664009e6403e9cb34f784db8f82256f54eca877dd2a4a88b45f65f3cd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.0
  problem_key: 3ba2542c67c5a1f4
  stem: gait_p0_00_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h -0.05 m
  cost:
    total: 4045.259668495004
    torque: 3974.91926308264
    posture: 70.34040541236347
  solve_time_s: 5.442956915998366
  iterations: 13
  sha256:
    gait_p0_00_vy_m0_10_h_m0_05.yaml: cb9e0a9be011c9788898075c5a818811af94e30ccfb9e325b49c80d617561835
    gait_p0_00_vy_m0_10_h_m0_05.npz: fd680fc048ac13f8c86f4eecba7a46d5c5c89ef0efc3b33784d50c7cc5777c92
    gait_p0_00_vy_m0_10_h_m0_05_fit.npz: 4706351daaae8ea15f24cb793e16ea116bff2d4222883415e8ce07635c714471
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.2
  problem_key: e4ba011fcfb97f70
  stem: gait_p0_20_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h -0.05 m
  cost:
    total: 4059.1098931052097
    torque: 3982.6824095438205
    posture: 76.42748356138921
  solve_time_s: 3.1789505499982624
  iterations: 13
  sha256:
    gait_p0_20_vy_m0_10_h_m0_05.yaml: 6aeb9ea7f32d6aa66a6bcf4af50ef5696cf838db822238be65fe06c779aece18
    gait_p0_20_vy_m0_10_h_m0_05.npz: b676d0adfc2a7862c373c3af1f8abfc6089842b51d0cfa638a164b419a2c2994
    gait_p0_20_vy_m0_10_h_m0_05_fit.npz: c60076378629652036ed224008a126a338f66f5e0cfad9b3e9f612e2340ef451
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.4
  problem_key: f1b1b1dc4c1af1a0
  stem: gait_p0_40_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h -0.05 m
  cost:
    total: 4070.365004519595
    torque: 3956.2343728401434
    posture: 114.13063167945181
  solve_time_s: 3.9739500689975102
  iterations: 16
  sha256:
    gait_p0_40_vy_m0_10_h_m0_05.yaml: f86a7a2b5c68c19dad26b9f1611fc38d48883ea92968fe3f7f40969486ab1a31
    gait_p0_40_vy_m0_10_h_m0_05.npz: 0da30cfb4242150fc1f7f60613d38d8dbb4dca97f4bea3a8f3846dee6757fb81
    gait_p0_40_vy_m0_10_h_m0_05_fit.npz: 7e39256ce7ae704cccacc3ce73f8e574f72a265946b2449aaf966d9f9a427abc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.6
  problem_key: 430edfb82976ffb1
  stem: gait_p0_60_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h -0.05 m
  cost:
    total: 4167.362049885375
    torque: 4028.8629376845242
    posture: 138.49911220085087
  solve_time_s: 3.23796696899808
  iterations: 13
  sha256:
    gait_p0_60_vy_m0_10_h_m0_05.yaml: a85a85c544d35090c3c15604ca8dea02deadc6b96073c29647f415d8a4675efe
    gait_p0_60_vy_m0_10_h_m0_05.npz: 99db82d7996ad9b1620d8b86fd34af78902aa07b1b0fbb879b42eb05acd52f46
    gait_p0_60_vy_m0_10_h_m0_05_fit.npz: 840f50bedccae9c03e732d5fd955a6a59d839c0b89175a1f88adf7f6d77b5364
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.8
  problem_key: a8139f61a5a864c7
  stem: gait_p0_80_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h -0.05 m
  cost:
    total: 4302.878061623763
    torque: 4161.462936541271
    posture: 141.41512508249133
  solve_time_s: 3.43176453000342
  iterations: 12
  sha256:
    gait_p0_80_vy_m0_10_h_m0_05.yaml: e66c8c85f7c2b4b6f3b38e4f9165ceb381f8a78086f06b020ba9898b514ca75b
    gait_p0_80_vy_m0_10_h_m0_05.npz: 3ce6cb91a78f1a6d678ca305fc2e9a973aa93100109c283ecf74a105bb6512c8
    gait_p0_80_vy_m0_10_h_m0_05_fit.npz: b65c5dc8481b03f5183e969b5c68ff6c41214281756ffde3f9518e1a7774ef72
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 1.0
  problem_key: e2b026f0fe203c3b
  stem: gait_p1_00_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h -0.05 m
  cost:
    total: 4469.1176890928145
    torque: 4325.671353168672
    posture: 143.44633592414334
  solve_time_s: 3.437004979001358
  iterations: 14
  sha256:
    gait_p1_00_vy_m0_10_h_m0_05.yaml: 453be1003f9295cadb95cbe1536045b270469028ac60ff9304041338ab0dedc2
    gait_p1_00_vy_m0_10_h_m0_05.npz: e0537787096013aeee5f9f8bea0a5912c30e30b2012ab61d97f33e001d904daf
    gait_p1_00_vy_m0_10_h_m0_05_fit.npz: 497a48e89b7b997f43a72ef11427be919103229f1c6e368963aff109abe87f68
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -1.0
  problem_key: 7ca3e4358c6f71ed
  stem: gait_m1_00_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s
  cost:
    total: 4037.9589485262886
    torque: 3902.073932852495
    posture: 135.88501567379387
  solve_time_s: 3.721572043999913
  iterations: 13
  sha256:
    gait_m1_00_vy_m0_10.yaml: ea0dd71362d9b2838b0bd676998525f5665aed6474404caf742a8085085711d1
    gait_m1_00_vy_m0_10.npz: 2a3de2816477016bffdb09f1fe5bb07b4b5d6553d3dadff768bba98b598c26d3
    gait_m1_00_vy_m0_10_fit.npz: b6b8eb13c53933bb4c9b025e631afbd9ce827683616aa3a543dd4f2577d295d4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -0.8
  problem_key: 8525843948444d60
  stem: gait_m0_80_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 3878.040066307688
    torque: 3742.298489514401
    posture: 135.74157679328647
  solve_time_s: 9.5060519510007
  iterations: 14
  sha256:
    gait_m0_80_vy_m0_10.yaml: acf3f2d3230808722cf5bc8295bce411634e6fa2ce1c5246f6689efa66a117bb
    gait_m0_80_vy_m0_10.npz: 6eb0235c206840c5db300d670a6718a7f72078e2298a58fad61a0967a54ad309
    gait_m0_80_vy_m0_10_fit.npz: 1f0d48168e2c82ea2fd0e9a49f1b7db8e699d03d99f3f83ba08b1f0a20521858
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -0.6
  problem_key: f6771efa2e6ae62e
  stem: gait_m0_60_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 3762.5194521894255
    torque: 3629.5005937497062
    posture: 133.01885843971937
  solve_time_s: 4.299196772000869
  iterations: 17
  sha256:
    gait_m0_60_vy_m0_10.yaml: c598f2f1da7d28fb78de53fb7b0f27d3474b7260cbb5fc64f297ad7ba797c4a9
    gait_m0_60_vy_m0_10.npz: ed69fb97136470c5da987367b5185af3410a76ba08cf53002b08027af70196b8
    gait_m0_60_vy_m0_10_fit.npz: 527c2b6067e76eaaff70dc78ffd81bb57a7fcceddd098384a10af066a60c62dc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -0.4
  problem_key: 3fa73f4f091a64f2
  stem: gait_m0_40_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 3698.286693239991
    torque: 3593.5198254874795
    posture: 104.76686775251206
  solve_time_s: 10.492609461005486
  iterations: 19
  sha256:
    gait_m0_40_vy_m0_10.yaml: 15e721646b58152c7a3810375281f7dae0dbcdc476a64bb8d4184a4f12f793d1
    gait_m0_40_vy_m0_10.npz: 0d49d2a51c189c6d8a78618049372222e1dda4d3ea1f5697633014e9957b20c5
    gait_m0_40_vy_m0_10_fit.npz: acd9d5ee4508ec48a4e14ff4119a1e8808cee8fff8e1a6d7cf80db9eab243e19
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -0.2
  problem_key: ff6c3ba111dbc56e
  stem: gait_m0_20_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 3727.4845602359896
    torque: 3661.101497657142
    posture: 66.38306257884784
  solve_time_s: 10.903985917000682
  iterations: 17
  sha256:
    gait_m0_20_vy_m0_10.yaml: 4e9251b706e08f3d71298ab820bacd1873de293e26213204499c6ebcb6a98a1c
    gait_m0_20_vy_m0_10.npz: 435268b6f8fd14038fc75182bfbbf1c09428f445be7f01ddff3c6ecb0d192c63
    gait_m0_20_vy_m0_10_fit.npz: 50f9e356ba0f3fdcc390e603ebc54da405e76bd05798b41abc3ebcf4953ae41b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.0
  problem_key: 7c8c067da55beaea
  stem: gait_p0_00_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3753.1007373375533
    torque: 3691.9350786838913
    posture: 61.165658653661566
  solve_time_s: 8.105749825001112
  iterations: 19
  sha256:
    gait_p0_00_vy_m0_10.yaml: cf736eeeefdcb59fc774dea424884f545d24ad1f3d3ce79696acca7a57cec199
    gait_p0_00_vy_m0_10.npz: 50204859a4470ff248f18a301e71a882ef7081ab2a31f27fe2ab57f0db6d2d1a
    gait_p0_00_vy_m0_10_fit.npz: 2c854dd1b77ed39175fc4c4378f88872ff9676f3b82eae76bb5ffcf1105ca566
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.2
  problem_key: c50a43ad2bbb02d3
  stem: gait_p0_20_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 3758.043299658792
    torque: 3691.19149078978
    posture: 66.85180886901193
  solve_time_s: 3.6160530659981305
  iterations: 16
  sha256:
    gait_p0_20_vy_m0_10.yaml: 0ced2ec28123f0daf6b48a765945df1541a48371a553e96b00067c8eab91294f
    gait_p0_20_vy_m0_10.npz: 3ebdd8a99636f3bfcd577dcf61443a2f3c565d3fd0f6fc475be5b368747d62af
    gait_p0_20_vy_m0_10_fit.npz: 9fc430b801ad38a2787b603bbc1c3d36fafd1c50c66c04018ea5dec741d21c3b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.4
  problem_key: a516ba23a0a876da
  stem: gait_p0_40_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 3758.753698833621
    torque: 3654.469394759163
    posture: 104.28430407445794
  solve_time_s: 5.992868373999954
  iterations: 18
  sha256:
    gait_p0_40_vy_m0_10.yaml: b5c70f26174776caee530868195f9d5d0031ee19b419ebb1d3a0ce1cb886ff1e
    gait_p0_40_vy_m0_10.npz: 1f5e0900497af21b898fcf611dd8594aa7d57a022c370a7968cf3c50be1bd20d
    gait_p0_40_vy_m0_10_fit.npz: fd4b8cb11c2c392e75e5d5d45bc720e859d29437e3b77cd5e13820689342dc79
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.6
  problem_key: 80fa7deda8d892fc
  stem: gait_p0_60_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 3853.9409805348578
    torque: 3721.8592844036043
    posture: 132.08169613125355
  solve_time_s: 5.3320943450016784
  iterations: 16
  sha256:
    gait_p0_60_vy_m0_10.yaml: cf8b9abf0f17163f90059b3b646253f771f086c0e882b9ba3f19df30c7dc3f4d
    gait_p0_60_vy_m0_10.npz: 12e4f22f300da72e64ef68ba5145d9d7aa984bb9e6636529c844a1be1da2c433
    gait_p0_60_vy_m0_10_fit.npz: 6075a2a93e9ee996eafdf50027c54262e8f0b1a1143cf90cd29503b636e8856d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 0.8
  problem_key: cfbcc5fb9ceb5646
  stem: gait_p0_80_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 4002.783263622361
    torque: 3866.450159095142
    posture: 136.33310452721872
  solve_time_s: 3.9461321939961636
  iterations: 14
  sha256:
    gait_p0_80_vy_m0_10.yaml: f7462ddd0d6b51f91bb64b5664ac5dae6b9f21aab0d8ba78b81705b7b1413f7b
    gait_p0_80_vy_m0_10.npz: 951f08943f3ad274df94cf2cac4d78811b48900668df7fc0724671b7fac70933
    gait_p0_80_vy_m0_10_fit.npz: 72a06575ff27c4f9fbb3ed414db7e155b14a13387f08cdfe0a15731da5132f74
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: 1.0
  problem_key: d344760ccd1a5891
  stem: gait_p1_00_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s
  cost:
    total: 4190.89870900553
    torque: 4050.413963098108
    posture: 140.48474590742177
  solve_time_s: 3.8534867099951953
  iterations: 11
  sha256:
    gait_p1_00_vy_m0_10.yaml: 9e38ea961d0d2f278e804adfa50f7b2694db0723885943b1981ed90d8c38d212
    gait_p1_00_vy_m0_10.npz: 16c295fdcf44725b06539069966c1a97a9efe0c8691ec58fdbd31aab567de6cc
    gait_p1_00_vy_m0_10_fit.npz: b4d7b53826a00adf6f1f7b10f8ef3440d0f44f2461100b6777bc635916879141
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:32423
- speed_mps: -1.0
  problem_key: 87d7056b73887356
  stem: gait_m1_00_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h +0.05 m
  cost:
    total: 4477.107144927999
    torque: 4341.705589835032
    posture: 135.40155509296707
  solve_time_s: 3.2066599710015
  iterations: 13
  sha256:
    gait_m1_00_vy_m0_10_h_p0_05.yaml: f165b0aa60ffbf91b783436ec7045364bea1258597f233a1b854f8441da80aa3
    gait_m1_00_vy_m0_10_h_p0_05.npz: 6d949993f8dc93b9529b53c9fcf92e42b2cafc6b59b64c74ee8fccf8c24ceb1b
    gait_m1_00_vy_m0_10_h_p0_05_fit.npz: a53ec3713ff312a9bde816dab71800381fe80b91050cc662ace04434b023ba2b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -0.8
  problem_key: 51ccc44be2daddf2
  stem: gait_m0_80_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h +0.05 m
  cost:
    total: 4322.441424532819
    torque: 4187.029932796204
    posture: 135.41149173661478
  solve_time_s: 7.9601567150020855
  iterations: 14
  sha256:
    gait_m0_80_vy_m0_10_h_p0_05.yaml: 20d69c224de9973d739cdb18f333206c6662c257fd583c8deae50386b38486f8
    gait_m0_80_vy_m0_10_h_p0_05.npz: 2eeb019e703e889d69cac44b2ffe6f72a81e78dda182fa953829491cffc050b1
    gait_m0_80_vy_m0_10_h_p0_05_fit.npz: a68154f5ad74384368a0c4563d8c1d02c1dc04554b4058f9057a9134171d927b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -0.6
  problem_key: 88613d7bb75325e1
  stem: gait_m0_60_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h +0.05 m
  cost:
    total: 4210.351482789107
    torque: 4076.6735372919793
    posture: 133.67794549712755
  solve_time_s: 5.2174240829990595
  iterations: 13
  sha256:
    gait_m0_60_vy_m0_10_h_p0_05.yaml: 50e8bbdd3fdd15ef35385b9ccc1f704680d62cc19150e94a0330605ff8cdc9a0
    gait_m0_60_vy_m0_10_h_p0_05.npz: b7acb731f8a0e3cfdddd6a2ac6d4244e4c945f7f32c684b009e85f8be04c732c
    gait_m0_60_vy_m0_10_h_p0_05_fit.npz: 1cbb15406202d6237e360b026cbd04e1df03d884e44af327f303d47ab7fc50d6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -0.4
  problem_key: e21ff9860d59b283
  stem: gait_m0_40_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h +0.05 m
  cost:
    total: 4140.133333103517
    torque: 4026.8990949068047
    posture: 113.23423819671228
  solve_time_s: 7.222378197999205
  iterations: 16
  sha256:
    gait_m0_40_vy_m0_10_h_p0_05.yaml: 91297f18591baf96682cdc2ecdba1bbddb229241e7781a5b2c244ccd4a1d89ef
    gait_m0_40_vy_m0_10_h_p0_05.npz: bc7f0a3fba3c2a66426ed0e40ce3717749ae92efb7513c1d1353bc8a18582c62
    gait_m0_40_vy_m0_10_h_p0_05_fit.npz: ee565f4c22b96deba1590136e047f13d2963194099b41fe124d7b68767086bab
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -0.2
  problem_key: ce41ae1c4648821c
  stem: gait_m0_20_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h +0.05 m
  cost:
    total: 4156.871945604733
    torque: 4081.1444010907226
    posture: 75.72754451401069
  solve_time_s: 5.2388894020041334
  iterations: 14
  sha256:
    gait_m0_20_vy_m0_10_h_p0_05.yaml: 09842e69508378b8bb4bf3b2d32695e714e672aaa8f845a7e2982bdd89fe30c1
    gait_m0_20_vy_m0_10_h_p0_05.npz: c8fba9b8040dcb62c5e09940bea7c4b485b372492d67bacb9c1c8cba030e47a3
    gait_m0_20_vy_m0_10_h_p0_05_fit.npz: ad24afe3fe4f95aa90cc21b3348763338e936df963a257460a668d2f007524de
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.0
  problem_key: ef8c0a30531f6f98
  stem: gait_p0_00_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h +0.05 m
  cost:
    total: 4177.434835796599
    torque: 4106.9471899271575
    posture: 70.4876458694417
  solve_time_s: 7.238716310996097
  iterations: 14
  sha256:
    gait_p0_00_vy_m0_10_h_p0_05.yaml: f6b058bc0a13f8505b1966fb8e031a131054bbd38de9cefc68df60a6d7d12d93
    gait_p0_00_vy_m0_10_h_p0_05.npz: 626fe58165e5e2993ef0971ce02bfd2b927447da2b2dd387ad2259b4cd2008e2
    gait_p0_00_vy_m0_10_h_p0_05_fit.npz: 0551ba4c51ef8e21db0620d5afb595049b0bb94dab3b686935ed42ff317b9585
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.2
  problem_key: 94b798b17b4a2b3d
  stem: gait_p0_20_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h +0.05 m
  cost:
    total: 4184.665995899593
    torque: 4108.525665180019
    posture: 76.14033071957434
  solve_time_s: 3.5513710610030103
  iterations: 14
  sha256:
    gait_p0_20_vy_m0_10_h_p0_05.yaml: dca7cd8db1154d76128a3c996ddf2fea764b365d9339b1dada236190ea8fd4d4
    gait_p0_20_vy_m0_10_h_p0_05.npz: de583379a2dc643ddab031bd5a4bef575003f0cfcec2e0d81b1f8cc5f8a0f2da
    gait_p0_20_vy_m0_10_h_p0_05_fit.npz: 55a4cd6236be56ebd08500c16b0d4152d544c3f3307848ac1577479cfdda80dd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.4
  problem_key: 817d137dfd88f83f
  stem: gait_p0_40_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h +0.05 m
  cost:
    total: 4194.997911059999
    torque: 4080.2142044533607
    posture: 114.78370660663796
  solve_time_s: 3.591374019997602
  iterations: 15
  sha256:
    gait_p0_40_vy_m0_10_h_p0_05.yaml: 7c669bbe12951acc4a8ff314971ebedbf08321626959aaa1d1addfbba63135e1
    gait_p0_40_vy_m0_10_h_p0_05.npz: 25a3baa3ed6de78ffaff2103ac6885ab523210371ba6b165788b2959a955e71d
    gait_p0_40_vy_m0_10_h_p0_05_fit.npz: 3dff451e4e8a1ab00ec9b85f0f33ab4da77245a92b4e9469d76eaa1bc83f691b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.6
  problem_key: b1bed04db5898872
  stem: gait_p0_60_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h +0.05 m
  cost:
    total: 4293.529315014653
    torque: 4155.044462300832
    posture: 138.48485271382086
  solve_time_s: 4.561913245001051
  iterations: 15
  sha256:
    gait_p0_60_vy_m0_10_h_p0_05.yaml: 6693facd77473adc979a8ebeed04a30f1a3855f0f526f20167a3c68e13b0ded1
    gait_p0_60_vy_m0_10_h_p0_05.npz: 3d58210eb753aacf6f3b0e129c601aab98882b269dbcc4011e56d95be2238eaa
    gait_p0_60_vy_m0_10_h_p0_05_fit.npz: c9cafe59e6743d6c5b00915faae2f2bf10e27836eb1d9e6e46348d76d89729b0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 0.8
  problem_key: 1cee764d78cc7887
  stem: gait_p0_80_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h +0.05 m
  cost:
    total: 4436.869069796245
    torque: 4293.582700022898
    posture: 143.2863697733457
  solve_time_s: 3.8802189389971318
  iterations: 13
  sha256:
    gait_p0_80_vy_m0_10_h_p0_05.yaml: 4054c9f94ab81237d7798b1c4ee688b2aa78248e039eafdab3c2b8fe4523d102
    gait_p0_80_vy_m0_10_h_p0_05.npz: 1aabf69363d76391af4140b6d106d4e43113f24c9a189815022f1e1dfd11276e
    gait_p0_80_vy_m0_10_h_p0_05_fit.npz: 85e948238899a27e539e61368e98b8cb19c6bf3cebabae643e905f4a3e9568bc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: 1.0
  problem_key: 97bf9e12c578df4a
  stem: gait_p1_00_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h +0.05 m
  cost:
    total: 4618.800829121388
    torque: 4470.786490826009
    posture: 148.01433829537967
  solve_time_s: 4.150860465997539
  iterations: 12
  sha256:
    gait_p1_00_vy_m0_10_h_p0_05.yaml: febaa1d103ec925ce776a499e16b0261f512aadae4a6a0a3e559ef776f8e5e8b
    gait_p1_00_vy_m0_10_h_p0_05.npz: db1adb41a8db8cafe8147e71c9568d96ccf668f309f2d896b97c0817f0b75394
    gait_p1_00_vy_m0_10_h_p0_05_fit.npz: b5e0d7bafb836fd24703ab7c938508278d7ff36f8c771034908885a612bf06fa
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:32423
- speed_mps: -1.0
  problem_key: 45d7edde229ba404
  stem: gait_m1_00_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h +0.10 m
  cost:
    total: 4896.09809309882
    torque: 4761.470426899475
    posture: 134.62766619934487
  solve_time_s: 7.105647111005965
  iterations: 13
  sha256:
    gait_m1_00_vy_m0_10_h_p0_10.yaml: 76fea0c5a580bd94abf3b54c3e41b1e7a04061f660c34aa8bffcd0b775a61f27
    gait_m1_00_vy_m0_10_h_p0_10.npz: d3528ddd3ad7bd43cba8d7d61e679a32d3cc7111de7b09522ca27aac9302d3da
    gait_m1_00_vy_m0_10_h_p0_10_fit.npz: 0d1f32315642978795992890aec1830790751f30023c02e57d41cbcba992d739
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -0.8
  problem_key: e52c15f550430207
  stem: gait_m0_80_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h +0.10 m
  cost:
    total: 4745.333829332192
    torque: 4610.483810894557
    posture: 134.8500184376349
  solve_time_s: 10.255993210004817
  iterations: 14
  sha256:
    gait_m0_80_vy_m0_10_h_p0_10.yaml: 4437564fab4ea9d0e399f8a7b56a5c68e778dbf8b139d3df286eb59328ee1728
    gait_m0_80_vy_m0_10_h_p0_10.npz: c0388f06e0ccfca96b6013a3f17d5c292646f2ed6e0bf1c60d526d8f4d9ed4c0
    gait_m0_80_vy_m0_10_h_p0_10_fit.npz: 9be07d5a052b90ac7ed8eb6a64717f80d3fd20d7367e0c330cf31ec34323c786
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -0.6
  problem_key: 2c2e70711687e7e5
  stem: gait_m0_60_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h +0.10 m
  cost:
    total: 4636.324380728388
    torque: 4502.461242083255
    posture: 133.86313864513343
  solve_time_s: 8.002918917998613
  iterations: 14
  sha256:
    gait_m0_60_vy_m0_10_h_p0_10.yaml: f42ead2d1750c21dc8f4f869ca222a0ca611612249aed0cfd3b056e51060fc5a
    gait_m0_60_vy_m0_10_h_p0_10.npz: 83ceb3993291119b138d0a9242a458958ab98682c21fb207376a4d3ad4d089e8
    gait_m0_60_vy_m0_10_h_p0_10_fit.npz: 85ab26971d1eac60fb16940b4769d2c0b092f3f6c8ff19dcaa10ec7b767d26ae
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -0.4
  problem_key: 74207ab2da5186a2
  stem: gait_m0_40_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h +0.10 m
  cost:
    total: 4567.161606429475
    torque: 4449.661601757312
    posture: 117.50000467216191
  solve_time_s: 7.438608522999857
  iterations: 18
  sha256:
    gait_m0_40_vy_m0_10_h_p0_10.yaml: ab2ac2d0316c214923e545e6a84f4da95273523123e0831bc921369c64371ed3
    gait_m0_40_vy_m0_10_h_p0_10.npz: 05649b2613517d64d52c2917320d91c3632eeb006bba62e54c9f3600f0475f78
    gait_m0_40_vy_m0_10_h_p0_10_fit.npz: ca6b218831f4dbcec45d3c85220f2553fc3a32bf371cce40764db0010e69d42e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -0.2
  problem_key: c70a37c86b358271
  stem: gait_m0_20_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h +0.10 m
  cost:
    total: 4581.535295317673
    torque: 4501.962600078539
    posture: 79.57269523913529
  solve_time_s: 7.233799569003168
  iterations: 16
  sha256:
    gait_m0_20_vy_m0_10_h_p0_10.yaml: 1fde9fc111c36b4f93e0afb5535cf3ef48f52c0ab729066fcf4e8739f718f90d
    gait_m0_20_vy_m0_10_h_p0_10.npz: 792f6e9931006f8b995cb6c713d58aa19718ba2089bed3fa57350cfcdd3296cf
    gait_m0_20_vy_m0_10_h_p0_10_fit.npz: 7b439cb298283bf29daed58cf3deff6422a490b6c9ca326e77519c027cf4c362
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.0
  problem_key: e9666fb100ecd94a
  stem: gait_p0_00_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h +0.10 m
  cost:
    total: 4602.4926803947965
    torque: 4527.88554924904
    posture: 74.60713114575638
  solve_time_s: 6.987292908001109
  iterations: 15
  sha256:
    gait_p0_00_vy_m0_10_h_p0_10.yaml: fb4cd8276a31cd41be015abf4dadbe391da965798b4be6fd26c0b4bcaeb8be74
    gait_p0_00_vy_m0_10_h_p0_10.npz: cff764112dea07f3249d93b22a6614a73e5765d1e743537d3428130e0caf03ee
    gait_p0_00_vy_m0_10_h_p0_10_fit.npz: 8c6356701a164171df22d6655b5f529803d990dde1a544d14af0669b03959250
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.2
  problem_key: 85f35237dc7456f6
  stem: gait_p0_20_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h +0.10 m
  cost:
    total: 4610.6277460134515
    torque: 4529.572760568388
    posture: 81.05498544506314
  solve_time_s: 3.5894044950036914
  iterations: 14
  sha256:
    gait_p0_20_vy_m0_10_h_p0_10.yaml: 813358974b2b7fe8645e2530e75697ac20ec7c7e6126b66766508dd20ebfea50
    gait_p0_20_vy_m0_10_h_p0_10.npz: ff19213d403080171d04c5893a757a65ba2da1e63a67ad95bc78280d1ff5a977
    gait_p0_20_vy_m0_10_h_p0_10_fit.npz: 57696d13098d4ee00205e565a53e0f43eae5864dbff4098e736543ba7c710c32
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.4
  problem_key: 749dbfcbf921fd33
  stem: gait_p0_40_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h +0.10 m
  cost:
    total: 4623.952921862338
    torque: 4502.052802736156
    posture: 121.90011912618178
  solve_time_s: 4.041699526998855
  iterations: 17
  sha256:
    gait_p0_40_vy_m0_10_h_p0_10.yaml: 4a5499d6ff65fd5fe4d74a3558cb1f8b32e8165dcee20d3a87528f5bacb8d50f
    gait_p0_40_vy_m0_10_h_p0_10.npz: b4261631fa8e12e791aa962c48220fe12b65098d061fa1d3292b94f8faa8e97d
    gait_p0_40_vy_m0_10_h_p0_10_fit.npz: 3facddcc8056fbe6c1fd234167645d9185e5d4c591d6dc2273dfa12249b01365
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.6
  problem_key: a151fa26dde1dc49
  stem: gait_p0_60_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h +0.10 m
  cost:
    total: 4721.872516308165
    torque: 4577.385495495451
    posture: 144.48702081271378
  solve_time_s: 3.0527801569987787
  iterations: 13
  sha256:
    gait_p0_60_vy_m0_10_h_p0_10.yaml: f846418e815f173395d09377487cd279e9d3844ae654f44cc8222b066f383735
    gait_p0_60_vy_m0_10_h_p0_10.npz: 8b4684398393c2f3c1bf5a073efdc5089c0dc76df606947380862fd65cb9cc33
    gait_p0_60_vy_m0_10_h_p0_10_fit.npz: 1406eb862441bfb228bfaf3c11044b07f43ab68bab7b8263695173b832598385
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 0.8
  problem_key: 795650f577ed1c36
  stem: gait_p0_80_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h +0.10 m
  cost:
    total: 4863.150920091837
    torque: 4713.260952434243
    posture: 149.88996765759336
  solve_time_s: 3.1275665649955045
  iterations: 13
  sha256:
    gait_p0_80_vy_m0_10_h_p0_10.yaml: 24c8715de30ca6586fbb5ca21ee68d1b5493e966441e19a70359fd3733287483
    gait_p0_80_vy_m0_10_h_p0_10.npz: 96bfa19bd4bafe767d79ce4c5f0bbb6674adf08200c46a86b04cba8172d9d344
    gait_p0_80_vy_m0_10_h_p0_10_fit.npz: e7fc58145dd5d1a469555ff07d2f32161338ea350b345630b237c6626ee84c0f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: 1.0
  problem_key: 0867f1f951a54f9d
  stem: gait_p1_00_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h +0.10 m
  cost:
    total: 5042.811628671887
    torque: 4887.615185402029
    posture: 155.19644326985787
  solve_time_s: 3.0910162219952326
  iterations: 12
  sha256:
    gait_p1_00_vy_m0_10_h_p0_10.yaml: cda7b9e15eeaba9fa802cce8c4203cba084b99072fd0a58d61277a46ad0ca3a1
    gait_p1_00_vy_m0_10_h_p0_10.npz: 1448463839fe5a9655df1ada286a37b47a86a6bc919a61dd20af3d51b7939087
    gait_p1_00_vy_m0_10_h_p0_10_fit.npz: 36480db351c4f282f963b42e8874b012d20ae52e2d8c6562cbd4528eae871304
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:32423
- speed_mps: -1.0
  problem_key: 9e0862e5db1a0343
  stem: gait_m1_00_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h -0.05 m
  cost:
    total: 4523.481478629266
    torque: 4378.338267873206
    posture: 145.14321075606077
  solve_time_s: 1.934705818996008
  iterations: 14
  sha256:
    gait_m1_00_h_m0_10.yaml: 321cee9abeea7a9578be84b3ef5542ddecac2045b4717443dfda761f1be7fd52
    gait_m1_00_h_m0_10.npz: 07d20b2742a1f030bea505cb77f7854d6edbfc3788abb72ab3e14d18cd3bb789
    gait_m1_00_h_m0_10_fit.npz: 0872f5a62e1ee4258a3ce7df9f987c71fb098c74f506d56b8eb5ef545c8f4aa8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.8
  problem_key: 572e73d6e51c7142
  stem: gait_m0_80_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h -0.05 m
  cost:
    total: 4385.432648914782
    torque: 4242.869864833007
    posture: 142.56278408177417
  solve_time_s: 2.119677155998943
  iterations: 12
  sha256:
    gait_m0_80_h_m0_10.yaml: e9da61f21e1b8c2344226029ed6db04c44431b852e10035adb6baf7fc6f993db
    gait_m0_80_h_m0_10.npz: e6f0204d8b4ba06e93e4a4f74c912309a9f0ab8abde092b1befe4e5395588584
    gait_m0_80_h_m0_10_fit.npz: 62b8edce69fb2951c0766a7606c911a0759bab15c75b7ec4bb0b841e45271d97
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.6
  problem_key: e5dee1af1f7703a6
  stem: gait_m0_60_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h -0.05 m
  cost:
    total: 4294.067409972884
    torque: 4154.034354150507
    posture: 140.0330558223764
  solve_time_s: 4.861792219999188
  iterations: 14
  sha256:
    gait_m0_60_h_m0_10.yaml: 08308dc113dde95e6b71b49bf95f1e5dbe1d241d0fd9f027cfd30984ff9cee3b
    gait_m0_60_h_m0_10.npz: bbd6c6fd590d221508f1ec21efca176d381a434093f52350da7351c196041867
    gait_m0_60_h_m0_10_fit.npz: b02af4f7768a4c560506ecf0759546420e8ecac9578adbf47f51888977ebb2a1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.4
  problem_key: 7a80cbf2b0bd8bc4
  stem: gait_m0_40_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h -0.05 m
  cost:
    total: 4238.633676363269
    torque: 4102.945270681621
    posture: 135.68840568164762
  solve_time_s: 6.066586927998287
  iterations: 20
  sha256:
    gait_m0_40_h_m0_10.yaml: 45b8ecb08c1d528936e2f824a4a5c0d0ff325a09428aea48ae03762e4211db21
    gait_m0_40_h_m0_10.npz: 5e0bffe63fd13da09a35eb9329cfc314ca77a039616cf74faa8f01877721bb85
    gait_m0_40_h_m0_10_fit.npz: b7687ff846ce2402c2549a29ec47341f49f59d302bd8fa8b604a4d02b04ac3de
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -0.2
  problem_key: 0c1fa24e7da1c0fd
  stem: gait_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h -0.05 m
  cost:
    total: 4241.6777156598355
    torque: 4146.700599263927
    posture: 94.97711639590891
  solve_time_s: 1.9104827169940108
  iterations: 13
  sha256:
    gait_m0_20_h_m0_10.yaml: 1332120fa49a6a1fb809b416d8bd18132f7ceed2ec7cbec7b5cbd5075a77e099
    gait_m0_20_h_m0_10.npz: 127d9f4196dde3aab0dae7f8583dbae77723b554d337124c6cacac181c84bca3
    gait_m0_20_h_m0_10_fit.npz: f492eb1d8d786f6210c120bd02e588c1548effbe197858a3bec1ab0404f1be0e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.0
  problem_key: 0b95d551f2aab2b4
  stem: gait_p0_00_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h -0.05 m
  cost:
    total: 4270.177394025318
    torque: 4185.4853314806805
    posture: 84.69206254463762
  solve_time_s: 1.8381419270008337
  iterations: 13
  sha256:
    gait_p0_00_h_m0_10.yaml: 9caf7dd9d3b997f6b6bdc024394b62d44c1c6b560ad6d5ff1c65ab0d0295a3e4
    gait_p0_00_h_m0_10.npz: d04ae8f5faeb593c9c3f140b620fd3b6c39ec1e7fd0ae72335b4110d5a61cdbc
    gait_p0_00_h_m0_10_fit.npz: f2361b9181427757ca9ec358e384a7be4dd5dde639ca22497d71c5ba264bdc97
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.2
  problem_key: 05fdff66a271d497
  stem: gait_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h -0.05 m
  cost:
    total: 4297.081060769245
    torque: 4201.279513952304
    posture: 95.80154681694019
  solve_time_s: 2.1195740929979365
  iterations: 14
  sha256:
    gait_p0_20_h_m0_10.yaml: 3001cda59e57eb4cb8620b0bb956c3df52be2c279f5ef7847aafca63bb577a01
    gait_p0_20_h_m0_10.npz: 7696b330de8d8df6d8f04aa31151704822781713e42b72704381430ec7f52a85
    gait_p0_20_h_m0_10_fit.npz: ea783c0575bd41e0ec39d2128b06c0afacbc1486f7baabc00e6efd94fcec8a40
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.4
  problem_key: 44a10650e0c0d465
  stem: gait_p0_40_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h -0.05 m
  cost:
    total: 4352.084897550404
    torque: 4219.603797710351
    posture: 132.48109984005322
  solve_time_s: 2.6240150689991424
  iterations: 19
  sha256:
    gait_p0_40_h_m0_10.yaml: 2817aa7f45c5acf61219d0f97eeb9752b4367c8f81a9d236a558907bdcea4b7a
    gait_p0_40_h_m0_10.npz: fa3461e1c0eb419df946e5189a17278a5922ca78e9d3153442087ed9e2611cd1
    gait_p0_40_h_m0_10_fit.npz: 98f3c03d1d75bd211e0d2b2a8c23d8b4c78bbb917ba678045db2d6c92de8da07
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.6
  problem_key: bec3a168aceb77f5
  stem: gait_p0_60_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h -0.05 m
  cost:
    total: 4459.403387813282
    torque: 4323.0457482804995
    posture: 136.35763953278249
  solve_time_s: 2.1245774469934986
  iterations: 15
  sha256:
    gait_p0_60_h_m0_10.yaml: 8f20625c978ae295d8f27ee80ebee0a589913deea791050f8606e2cfec1d336e
    gait_p0_60_h_m0_10.npz: 273966a6b655391227eebe71c4cd27daecb5fe54354b5aded613fed03540497d
    gait_p0_60_h_m0_10_fit.npz: 7f128d547e9bc692d87f8850bd8eb06794b69f462d2e6f584bec16bf5646d6a5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 0.8
  problem_key: 4c542d15638909e5
  stem: gait_p0_80_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h -0.05 m
  cost:
    total: 4597.554076945264
    torque: 4459.346075582915
    posture: 138.20800136234874
  solve_time_s: 2.0232210460017086
  iterations: 15
  sha256:
    gait_p0_80_h_m0_10.yaml: a074b74c8af5c14ce6211c51785ea970e7dd1f0852186963d9e6b54950324b76
    gait_p0_80_h_m0_10.npz: e6f4b4caab4f046429857068525bc4631d0d45c40a3e4b866f28a7acd8b97e9f
    gait_p0_80_h_m0_10_fit.npz: 938f58d9ab535a82be203b3744cf14b9156dbd0988e7cfd9592f5102c3e6398f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: 1.0
  problem_key: 72e0f0d35596377a
  stem: gait_p1_00_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h -0.05 m
  cost:
    total: 4764.98215063392
    torque: 4625.4401350396165
    posture: 139.5420155943037
  solve_time_s: 2.3219426200012094
  iterations: 14
  sha256:
    gait_p1_00_h_m0_10.yaml: 614e9269e572ca562d9a8b68ef63bb6498b36f2ed1100fb1c573347567cad53d
    gait_p1_00_h_m0_10.npz: d196fd73319e7241557636768761482cd7e402093f7aec594919a334c49dd658
    gait_p1_00_h_m0_10_fit.npz: f232761e0507d80c4d45c4583888846a62a399f25537037167025b0a64653c56
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:32423
- speed_mps: -1.0
  problem_key: cd40da3e20e4e930
  stem: gait_m1_00_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s
  cost:
    total: 4261.619184313225
    torque: 4123.900068914571
    posture: 137.7191153986532
  solve_time_s: 2.588186469001812
  iterations: 16
  sha256:
    gait_m1_00_h_m0_05.yaml: ecf6ab84877c3f325d318d7344923da67324827b50eb7b917cffe0aef54d2011
    gait_m1_00_h_m0_05.npz: 1c7d5d682c5288666c6df7d0279bc5dcea652be8c64961af9e79d1117f214a94
    gait_m1_00_h_m0_05_fit.npz: 1dd13b2d31506951974314e97c10ba2ba74cbd0645ad67621cdc0df321133fc2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.8
  problem_key: be3faa34526dd8cb
  stem: gait_m0_80_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 4118.460601594722
    torque: 3982.9388454424457
    posture: 135.52175615227625
  solve_time_s: 2.1770374800034915
  iterations: 14
  sha256:
    gait_m0_80_h_m0_05.yaml: 9671582f28472fb807815a10f0d1edc142fba347b4ccfab98c4e455c704a55a8
    gait_m0_80_h_m0_05.npz: 1b54c670ddbaa9b76e04bd4e24517e21d5f1fe1319a15653d1cf847f80aee1af
    gait_m0_80_h_m0_05_fit.npz: f829a30ab76a0bb1d7d9a3fe464e692947f6ec635ebac352449650a5b236fec9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.6
  problem_key: '1707342034540751'
  stem: gait_m0_60_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 4020.8979215202435
    torque: 3887.4522535960673
    posture: 133.44566792417618
  solve_time_s: 7.7811373110016575
  iterations: 22
  sha256:
    gait_m0_60_h_m0_05.yaml: 95cdfff86847c8826652aff2813caa8ad44ccfe1aa8f683b2b0d46656c45ea58
    gait_m0_60_h_m0_05.npz: 2ffeb34938fbcd5a8a40c7bd114b222f108a7c1876a2b09055405356f13d2c54
    gait_m0_60_h_m0_05_fit.npz: bf7c524f62eca9252f8981f04e865c1a6e777bc332d740fbed7742a052af0305
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.4
  problem_key: 551223a3c4914829
  stem: gait_m0_40_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 3959.3104429239297
    torque: 3829.7864267986447
    posture: 129.52401612528521
  solve_time_s: 12.05985311800032
  iterations: 31
  sha256:
    gait_m0_40_h_m0_05.yaml: 4dc684248a7e773e5ee37c952e847c1946872b9252522fdf382467c4a8438879
    gait_m0_40_h_m0_05.npz: 0545c4aa6c10fb280aa82f66233530e49d0baf7384785750b37dcbda96409283
    gait_m0_40_h_m0_05_fit.npz: 3305b2aac682b69cb5804846d2bfceb488a92ace6c375ab0e541fb8cbebfbd2b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -0.2
  problem_key: 7da09a2b4d715807
  stem: gait_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 3956.5738119477237
    torque: 3865.6742787660896
    posture: 90.89953318163398
  solve_time_s: 4.678205329000775
  iterations: 33
  sha256:
    gait_m0_20_h_m0_05.yaml: ea5c6964db4b40e5d88224bc161944e5e7f20922a9faee17f34bd7d3bdb4d354
    gait_m0_20_h_m0_05.npz: 4bf8b1ab9869daae8b54b50e5f554ab531de4d69d12894ddbf016e9aa03e1f39
    gait_m0_20_h_m0_05_fit.npz: 26c58442a02293b153d6be8958a7245a9f41baf3cdb73ac5b297698e015d0882
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.0
  problem_key: 6911ccc93474c59d
  stem: gait_p0_00_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3980.185802746776
    torque: 3898.7822907217255
    posture: 81.40351202505036
  solve_time_s: 5.2807470690022456
  iterations: 31
  sha256:
    gait_p0_00_h_m0_05.yaml: 224d16238e1e1af9053a8435debadad1a1417da64cdd74c74b756ae40fa0356e
    gait_p0_00_h_m0_05.npz: af5d5bb406a1ebd6cac2a6e9d9950f5dfec6fc9332671141075e3e0cc034f105
    gait_p0_00_h_m0_05_fit.npz: 3f8696dda22581e04ad98627dfb922e9e1bfb05ce7856449bc4257004cbc9163
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.2
  problem_key: 178b79db61715a02
  stem: gait_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 4002.283151255083
    torque: 3909.5318792226235
    posture: 92.75127203245954
  solve_time_s: 3.572605567998835
  iterations: 27
  sha256:
    gait_p0_20_h_m0_05.yaml: 6c143f9e4b6d3c402b1e337f88fff08391cc7af639e911a3f20e0916835e0216
    gait_p0_20_h_m0_05.npz: 9f284c17d4b5012cef9d106b802df3b3696cf250cec08e5cd481dc911e01b8dd
    gait_p0_20_h_m0_05_fit.npz: d53d8a73740d939e6a264849ba9171449d29b95120bed28f5a3264ece6ea77b4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.4
  problem_key: cdaab9b48da1d066
  stem: gait_p0_40_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 4052.4697366400815
    torque: 3922.65006085352
    posture: 129.81967578656176
  solve_time_s: 3.9896150290005608
  iterations: 24
  sha256:
    gait_p0_40_h_m0_05.yaml: 51d5a9dd84e3857db08230b17b99718cb5c7069ab022bfec433f945dec84f33a
    gait_p0_40_h_m0_05.npz: c5a2b6896caa9eed90437b966d20a04c74a21546897a1d99d2d201e3eb53d0ed
    gait_p0_40_h_m0_05_fit.npz: 353f5af0ab94d0b73f1dfddc23ad544e9012a678c6b789890e44e05bc29ed623
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.6
  problem_key: dc6761f7c0db4c49
  stem: gait_p0_60_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 4156.892075754405
    torque: 4022.3318435895912
    posture: 134.5602321648137
  solve_time_s: 3.124836385002709
  iterations: 21
  sha256:
    gait_p0_60_h_m0_05.yaml: 76a9ddd6ed3d4d64ebe5409daebd40933c5b931d9c65590366eeadb4531dad29
    gait_p0_60_h_m0_05.npz: 2a10512d396527f8f10b440f7d0e8f13b8f9374c084e4e9a8933b6b5372e4b9e
    gait_p0_60_h_m0_05_fit.npz: ab26c4ce32076369e3208d5d1358d618efdfdb4238cc660b1d5c94eed014682a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 0.8
  problem_key: d74320ee212ae7c0
  stem: gait_p0_80_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 4293.260304109547
    torque: 4156.209604037136
    posture: 137.050700072411
  solve_time_s: 2.1396611079981085
  iterations: 16
  sha256:
    gait_p0_80_h_m0_05.yaml: f3f2ad602c0d690a11844308867c311172c59a9c936a86848eb9b61bb7fc856a
    gait_p0_80_h_m0_05.npz: d510813a70cfd631066f2d197ba5f6a6357811ff0f268d42b5beab896a6b08e9
    gait_p0_80_h_m0_05_fit.npz: 17a47d120d0e3fe59a1afc6d92d5d5c241c9dc5c47e9120b597db8076e9a0396
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: 1.0
  problem_key: 6190c99ef87244bb
  stem: gait_p1_00_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s
  cost:
    total: 4459.864890278725
    torque: 4320.910619554208
    posture: 138.95427072451707
  solve_time_s: 2.9779359320018557
  iterations: 21
  sha256:
    gait_p1_00_h_m0_05.yaml: 5e71bac982ab3ca8351bca2e11ba9b150ccee37e9f514d1e7eb7f47f53da5bf5
    gait_p1_00_h_m0_05.npz: a0d0aaf3dd973f630800cac00fcbd792cf70a416bf294619979cd171129687d7
    gait_p1_00_h_m0_05_fit.npz: 6a86ab616477409dc14babadd038d9eefbebb92b2487f33afe9367958cdedc14
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:32423
- speed_mps: -1.0
  problem_key: 3bf5868aaa1ffa9e
  stem: gait_m1_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.90 m/s
  cost:
    total: 4028.608047076497
    torque: 3896.897951887018
    posture: 131.71009518947912
  solve_time_s: 2.5106692600020324
  iterations: 17
  sha256:
    gait_m1_00.yaml: 88e91dec86d0d224234d5e3ee7238e23a24a7b81dac8802f7994d8dd59a8ec2f
    gait_m1_00.npz: ac22b8a437c58451a6617ebf172f9b025016b20dcf341353af43de702d148ead
    gait_m1_00_fit.npz: cb0fd45c05871e419d48d072303de35ec1bbbc54380a2787378d7aa7a02c1f76
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32377
- speed_mps: -0.9
  problem_key: 867777dd778fe2b2
  stem: gait_m0_90
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 3942.408238015011
    torque: 3810.483369442628
    posture: 131.9248685723834
  solve_time_s: 2.871361553996394
  iterations: 14
  sha256:
    gait_m0_90.yaml: eef85c5953cd09808fdc69708edebeba10176c495067c4ec85b3d57323fa675b
    gait_m0_90.npz: 0482a7ca900dbbb417c863eeb265020aca41554aa3d05833c4a7a86d877142eb
    gait_m0_90_fit.npz: e0ed94180702a16b3911d886d2a7543657be3464d900229adb31967920b3d971
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.9
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32380
- speed_mps: -0.8
  problem_key: c100694bd692d15e
  stem: gait_m0_80
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.70 m/s
  cost:
    total: 3868.298196715025
    torque: 3736.6338896715138
    posture: 131.66430704351126
  solve_time_s: 2.1725329009932466
  iterations: 15
  sha256:
    gait_m0_80.yaml: 70742e5ee936e7e285cb12da264be345c878c0c011d970aeb94279c9fb148319
    gait_m0_80.npz: 1775f7d7c4b944fb258ee9db646c069ad6f99b64c4882846f7ea737e38b773ad
    gait_m0_80_fit.npz: 48c6bd468bae79bd8aac59d727d95f6b07c82dc23051a996fbcd3d83db9e6501
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32380
- speed_mps: -0.7
  problem_key: 2296774613aad940
  stem: gait_m0_70
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 3805.101075430802
    torque: 3674.136088977398
    posture: 130.96498645340444
  solve_time_s: 2.497982986002171
  iterations: 16
  sha256:
    gait_m0_70.yaml: 4b988d9faf013278a71ada34cddc8f42b28e04ff3ba902a6ef287cde2acf1096
    gait_m0_70.npz: 6978cc3802039b8e764850a6c80233e0fd416773b75788046f415827b2bbf44a
    gait_m0_70_fit.npz: 73c8f47fdb5624e0b40e9922527bd5506f5fbd02e708482d32f0eb5edd5c5a76
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.7
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32380
- speed_mps: -0.6
  problem_key: 7b5928a8bfdafc88
  stem: gait_m0_60
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s
  cost:
    total: 3751.8766584765885
    torque: 3622.5367827923083
    posture: 129.33987568428037
  solve_time_s: 1.9697416009948938
  iterations: 14
  sha256:
    gait_m0_60.yaml: 17b1d0f7a6b5656733a9b89e6b3d800bdf37384e660134229b5ab834c93cc3ff
    gait_m0_60.npz: 0942ca7c3344b1e1c0673449f71f4dedea56049a72a99c5c3238ef8f57a9b661
    gait_m0_60_fit.npz: 293ab78668128f2137857a6dfe1339ed1c9b13b45aca18776f321ff279e46e18
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32380
- speed_mps: -0.5
  problem_key: ebc736f9b3919742
  stem: gait_m0_50
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 3709.738901781113
    torque: 3583.1963440252475
    posture: 126.5425577558652
  solve_time_s: 2.1724988979985937
  iterations: 15
  sha256:
    gait_m0_50.yaml: 0a56a8edce4a139665dc6922c856f21a2452b170902454079ad92fd31bc0c117
    gait_m0_50.npz: e8dae13ad7ae0a4494dc09c3c3b98b42c4f726799fa1e239b98a5c7599d50b8b
    gait_m0_50_fit.npz: b1fc68c99da91a6a042333103aa3a850ce1b03d8911534d9a8d70145302946c6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32380
- speed_mps: -0.4
  problem_key: b25e17e25b5dbf26
  stem: gait_m0_40
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.30 m/s
  cost:
    total: 3679.2883690119365
    torque: 3557.036075640806
    posture: 122.25229337113048
  solve_time_s: 2.618506235994573
  iterations: 15
  sha256:
    gait_m0_40.yaml: f2e02e7f842bae9f7487ad48003603a4cba25397c715a1131a33141e25a54533
    gait_m0_40.npz: edbea64e9a4f70b7fe917b7e98479646621c88c9cd8edd85a94e5ff0817dffee
    gait_m0_40_fit.npz: ff191018a20a4c12f3eb047701d957ba2235dfa2c82b81807b9a95dda90e38fd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32380
- speed_mps: -0.3
  problem_key: 14b188785a0e7342
  stem: gait_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 3666.0067991767114
    torque: 3567.271189837628
    posture: 98.7356093390835
  solve_time_s: 2.075970330995915
  iterations: 15
  sha256:
    gait_m0_30.yaml: 6667707c0c2a18ee17721d57b24bca6a036936c93b42a3021e5075f1e8e3830c
    gait_m0_30.npz: 6c8948e61e940ea0b96e6f94a2f4b942a711ea0b171a9d2125623a9b8a7f13af
    gait_m0_30_fit.npz: 405ac002a183d53063b980a2c30c50c38da04cd1eac0730b63be1dac99b23f25
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.3
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32380
- speed_mps: -0.2
  problem_key: 6f6d4431b25d644c
  stem: gait_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.10 m/s
  cost:
    total: 3672.294851954849
    torque: 3590.562542694404
    posture: 81.73230926044528
  solve_time_s: 1.6450971379963448
  iterations: 14
  sha256:
    gait_m0_20.yaml: d945510a4e6f17354bf1d69e61edc9ab21c2d3b35a9dae7c0480af04746c796b
    gait_m0_20.npz: 8807a4dadf4e58b155a6e15bd9ccd8e6cb9c6fe90f87fcd55fb79e9fb13914e8
    gait_m0_20_fit.npz: 74d2b0e3eaae35e5fdb3fda170299421061add04191cfc9e28fe2dca0a2075e5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32380
- speed_mps: -0.1
  problem_key: a232e2ed3761fbb0
  stem: gait_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3681.663609610486
    torque: 3608.0520159298426
    posture: 73.61159368064372
  solve_time_s: 2.3465407760013477
  iterations: 14
  sha256:
    gait_m0_10.yaml: b45eae6edad292dc57afcbd3c09a8ee10c491505458e875c2edd955363986c4a
    gait_m0_10.npz: e3f5ec715b96997a62b53af203c2665f8f03f81850c94f5e944db636609b4d6c
    gait_m0_10_fit.npz: be457b849a70761176aeb05b4736e42b7f37af3e2bf21a74a00f4ebc0a6b40c7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.1
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32380
- speed_mps: 0.0
  problem_key: ccb30e4a61890092
  stem: gait_p0_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: cold
  cost:
    total: 3690.1387361381576
    torque: 3618.8105127131544
    posture: 71.32822342500337
  solve_time_s: 4.200750368996523
  iterations: 38
  sha256:
    gait_p0_00.yaml: b352904ad6688194708b99d646591290db9812e77ffe98158982317863c8966f
    gait_p0_00.npz: 139348d2a8bfa161f2c21e2ac59cdf2c12aea40eec9a17ce9793d49eecdbcbae
    gait_p0_00_fit.npz: d90d67287411d83331c0dc93abb78fdd86ebba7b1aa605e583e26df89b54e923
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32377
- speed_mps: 0.1
  problem_key: 79ddfe0dd5cba7d9
  stem: gait_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3696.943799611682
    torque: 3622.7528318928644
    posture: 74.19096771881776
  solve_time_s: 2.383816970002954
  iterations: 14
  sha256:
    gait_p0_10.yaml: 9e1c67ba59c5e98a45afaf68c33e5c17cd901734c7c3f281ca89e7e0a508ff6c
    gait_p0_10.npz: 34f883ae7626991009159ff6c39b9f40af016c4ab02eed8989e8a2a54e1cd05e
    gait_p0_10_fit.npz: bec5688abff9f839789de23c3ede90ccfb27f5e2e2cbee1c9e56d742cb36fb05
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.1
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32377
- speed_mps: 0.2
  problem_key: 165c6ea49542ef45
  stem: gait_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.10 m/s
  cost:
    total: 3702.4716447725928
    torque: 3620.231367256984
    posture: 82.2402775156089
  solve_time_s: 1.7024953619984444
  iterations: 14
  sha256:
    gait_p0_20.yaml: da6988de15ccc83b6c4f209b07d4897fcbbaf4b87ec49d8043d1198d660bb3c5
    gait_p0_20.npz: 5e08c14e740cc57783f404cf083c779b803112e03f79e3c655fe391ab7e63d40
    gait_p0_20_fit.npz: 79d6d66f2844ade580abf3b236b537926da58533fc743efe9c104f69e726089a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32377
- speed_mps: 0.3
  problem_key: dd301586bc4742c8
  stem: gait_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 3711.153480141312
    torque: 3612.6645784117663
    posture: 98.48890172954556
  solve_time_s: 1.8180236929983948
  iterations: 15
  sha256:
    gait_p0_30.yaml: 644fd3b410eb9833f266a041b858ee6edc3bde6a762260e3c7d26bb0e3597dee
    gait_p0_30.npz: fd9f3951d70ea046203cc606f210aa910d8695c1939e6a7c91e1a2f6808c7f1d
    gait_p0_30_fit.npz: 83c66f23ce31016d1be45e2a6564ddbcf6720a369df91c4e72a90cd424da4213
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.3
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32377
- speed_mps: 0.4
  problem_key: 8cfa5a02e506d8d0
  stem: gait_p0_40
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.30 m/s
  cost:
    total: 3739.4873537407125
    torque: 3618.3816040914066
    posture: 121.10574964930603
  solve_time_s: 1.9756371490002493
  iterations: 16
  sha256:
    gait_p0_40.yaml: 32a385e6e340a128ce616bb35ff614da1fad312bbaa0e2f269430ae6315a4724
    gait_p0_40.npz: 2cb330611cce329c63b222b67b6546b02cea73c2f4200c22cf83111f67159bd4
    gait_p0_40_fit.npz: 190a8ba66bbcbf2d068f93a6cc2fc009782802c8ae417825bd7071a1eb10f690
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32377
- speed_mps: 0.5
  problem_key: 864c7bfa81b344c3
  stem: gait_p0_50
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 3784.983071749453
    torque: 3659.6621416105545
    posture: 125.3209301388983
  solve_time_s: 2.653657504997682
  iterations: 14
  sha256:
    gait_p0_50.yaml: 177f0a56675bffeb056c3f0ba97ee9be69624777c17ee978642bb13ca3fd7cc4
    gait_p0_50.npz: 24cab4be6986218009bc9a56797d4632ee1a8082b06c26334363a0a0556885b8
    gait_p0_50_fit.npz: 4a1c91748d48bb8a16a03c48d37bebac5e6ee71c86c750ae12a908e77c41bd31
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32377
- speed_mps: 0.6
  problem_key: c0104bd47a5d4797
  stem: gait_p0_60
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s
  cost:
    total: 3842.9685440507265
    torque: 3714.7044288356765
    posture: 128.26411521505
  solve_time_s: 1.9506023849971825
  iterations: 16
  sha256:
    gait_p0_60.yaml: a891f0aeaf10e1540d8b6d4dca54d53c8b85581f0f2f6ed53b02c22b6d89f066
    gait_p0_60.npz: e3f2e3aea2f62e4e0fb65bd078bd9d7445acc7f3b7f97ece76b4cd399b315068
    gait_p0_60_fit.npz: b5d112ed4dacf75e10726b418d907747ee6763fe95ff91d248d16db97adfce7e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32377
- speed_mps: 0.7
  problem_key: 608713f24468690d
  stem: gait_p0_70
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 3912.9481142501163
    torque: 3782.6479845429544
    posture: 130.30012970716183
  solve_time_s: 1.7244137110028532
  iterations: 12
  sha256:
    gait_p0_70.yaml: 2dba6ac433faac210cbd67e7fd3e2b529b8aa5f5e6b5c0271d1079893eab60f0
    gait_p0_70.npz: 04e591071bc1c4954dbb1317218f8f3f21c0744f5911f51ebae5ae24646928a0
    gait_p0_70_fit.npz: 4f99e96af8d68a9bc29d039e202758bc182ceb0ab52848e8935df12b9451292a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.7
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32377
- speed_mps: 0.8
  problem_key: 68b0a1768cd4b3f5
  stem: gait_p0_80
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.70 m/s
  cost:
    total: 3992.753192879158
    torque: 3860.673305498562
    posture: 132.07988738059592
  solve_time_s: 2.2099072100027115
  iterations: 12
  sha256:
    gait_p0_80.yaml: f3fd716bc6188ef8856edac5f035dc021fe6e3a0c04b29adeaec192df0bc40f0
    gait_p0_80.npz: 730c18f88978a996a463af7ab467f39805d7a5803e360b03e22a5f0c1028c743
    gait_p0_80_fit.npz: e4c4faef4d47611817e6e17d7224fc3d0b60afdcaea090560f15674d37c75dac
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32377
- speed_mps: 0.9
  problem_key: d403c7475bc34940
  stem: gait_p0_90
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 4082.1886286510126
    torque: 3948.2753719213088
    posture: 133.91325672970365
  solve_time_s: 1.8166240290011046
  iterations: 12
  sha256:
    gait_p0_90.yaml: df81c46fdbe0498dfbd977ea65d71ce596f771efb9af161841607963da1523fc
    gait_p0_90.npz: b3808b7fdbf8c0ca5bd6c7e92142af363e0d8e8e619aca3a0217985cfe6b5962
    gait_p0_90_fit.npz: 69c3cc8fec3968bbaa82c76f57f9e5682f8ac8cc051b6b8245defcd23f6a771d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.9
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32377
- speed_mps: 1.0
  problem_key: 9fe59a3f0586b218
  stem: gait_p1_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.90 m/s
  cost:
    total: 4181.313505731659
    torque: 4045.339490230085
    posture: 135.97401550157363
  solve_time_s: 3.0521126259991433
  iterations: 19
  sha256:
    gait_p1_00.yaml: 5031d3bd73f3c150ffb7194d5a36ea86d6c63779a6ee25443050a0121dde54fe
    gait_p1_00.npz: 06a77b01ee85d53d038a15370154507b3b930443ce341f6984dc3010e0cc39d6
    gait_p1_00_fit.npz: 356a1323b87516f47ab8bd65bb3130be6a17824b0e35172b63aba15d64effae3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:32377
- speed_mps: -1.0
  problem_key: 44f6e9482171db06
  stem: gait_m1_00_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s
  cost:
    total: 4467.74098776875
    torque: 4336.848482919834
    posture: 130.8925048489158
  solve_time_s: 2.3252650709982845
  iterations: 16
  sha256:
    gait_m1_00_h_p0_05.yaml: 96755c7ca3bcf1c03de88db4ec2572ad652a12c400845e7e4230fcca264dc741
    gait_m1_00_h_p0_05.npz: 8edbf9594be2876025faafbf300f70fd44cc1f27fba1990dc20a035e2c79b323
    gait_m1_00_h_p0_05_fit.npz: 927d7338cefdd8fca2ee10c334b11b46544eba0071b4b20f0d44620db757f6cc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.8
  problem_key: d1ee7f08638b24ca
  stem: gait_m0_80_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 4312.646790995632
    torque: 4181.511060882453
    posture: 131.1357301131786
  solve_time_s: 1.9344812380004441
  iterations: 14
  sha256:
    gait_m0_80_h_p0_05.yaml: 75bb3e173783071bc1261942003f178486d2139acf34577ce07e106d38983841
    gait_m0_80_h_p0_05.npz: 5dc4434a7578885162eda07a802a0b324243b3ab385c8844bcc3460e33ee8cac
    gait_m0_80_h_p0_05_fit.npz: 5670acbc4b14952382cdb8479a5eb1d215124db3a93b5d963484ea70cb0f2c18
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.6
  problem_key: 3076e8fdb52173d8
  stem: gait_m0_60_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 4199.581770404071
    torque: 4069.7067988655335
    posture: 129.87497153853707
  solve_time_s: 5.591038021993882
  iterations: 16
  sha256:
    gait_m0_60_h_p0_05.yaml: f93eba95678b4bfbae27dc13a660ddec4519f48b1304854774fcb3c52c54580d
    gait_m0_60_h_p0_05.npz: 8af41c3d5b3e3a48fcde060b7cb390178069712dbcb72bc821af6739b7951c5e
    gait_m0_60_h_p0_05_fit.npz: c0742ce01e85360c33bfd18d45fd0146a2849c18655fbedfcfd0f2bbf1e8fc9b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.4
  problem_key: 3365ff120c1403e3
  stem: gait_m0_40_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 4122.78001185041
    torque: 3996.282274809417
    posture: 126.49773704099366
  solve_time_s: 8.257925762001832
  iterations: 25
  sha256:
    gait_m0_40_h_p0_05.yaml: 0ac81bb1a8a6aeb010c5b7ee2536a1e9af94789f7c9fa4a0e460f0abb581cd1a
    gait_m0_40_h_p0_05.npz: 40d6abaf288d817a2e1f980015024149c9d7e32896f9e737f03011dce562e050
    gait_m0_40_h_p0_05_fit.npz: 6c41f2c942bf47eca2b81545e0017b0e502e0a1a90fe2a0a181160f4bf0dc65a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.2
  problem_key: cfc100a8fe2ef42e
  stem: gait_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 4101.868654448599
    torque: 4009.3659827855886
    posture: 92.50267166301076
  solve_time_s: 5.0443595579999965
  iterations: 26
  sha256:
    gait_m0_20_h_p0_05.yaml: eae1ecc2c8e7bbe4843762d4b9456cc83495ad1f28f1373a877c1f398fea7ba7
    gait_m0_20_h_p0_05.npz: 824a027cc1820984678a297c992419fe8a3035c8b96f62af25b55d9381916687
    gait_m0_20_h_p0_05_fit.npz: 662aec36f619ad93739291a9b0ba4f880af4058cafc405d546ab35d5a633aa45
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.0
  problem_key: 7906e9895f6bf352
  stem: gait_p0_00_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 4113.888823002578
    torque: 4031.852471566806
    posture: 82.03635143577142
  solve_time_s: 4.127178820002882
  iterations: 29
  sha256:
    gait_p0_00_h_p0_05.yaml: 417d03b636bd449a10923592d60713dce008fcf8cc5d3e84419bb11cc6adeaee
    gait_p0_00_h_p0_05.npz: 57fdbbf7b8058fb2ae1e44e9bba71040ca4919379d9b6af7d63190ddd9051db4
    gait_p0_00_h_p0_05_fit.npz: 877591b59c3bb7861c66ede0fdddda4f08b157e55ebfcd2f2c26bf57685de1bf
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.2
  problem_key: ec513e8496577766
  stem: gait_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 4128.992833572732
    torque: 4036.122275248112
    posture: 92.87055832461998
  solve_time_s: 3.7759282030019676
  iterations: 27
  sha256:
    gait_p0_20_h_p0_05.yaml: 21c4e97d754787da5c663aa3350190f40f36e4a30c2fd31bfbad373f21f9f79e
    gait_p0_20_h_p0_05.npz: b7ebaccdd1d5507ae08ef197122ee0494fb71db856438a75cea276f5547f4a26
    gait_p0_20_h_p0_05_fit.npz: 1abf8ed984a9dcfebbb19497a029cf0ebb59ba1197d16b6417fe395b833afd28
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 76247e18e9e58e95
  stem: gait_p0_40_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 4175.989488823781
    torque: 4047.329722253318
    posture: 128.65976657046338
  solve_time_s: 3.930580275002285
  iterations: 25
  sha256:
    gait_p0_40_h_p0_05.yaml: e2cc095815e61111f5ebec49b8c810500a33c38667c26483045c35a3580ee938
    gait_p0_40_h_p0_05.npz: a888dc9fac6bd6726909fe8b9bc64c775572a000bc2527dc3ca5f1e00b69ca0b
    gait_p0_40_h_p0_05_fit.npz: 53427a7f2dd5f4a7e7687899af6cbcab123586bad86c537749e1cac8bcaac00a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.6
  problem_key: 58cc71e159f3c8a0
  stem: gait_p0_60_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 4281.956582494681
    torque: 4147.4464646978
    posture: 134.51011779688065
  solve_time_s: 3.4382440430053975
  iterations: 17
  sha256:
    gait_p0_60_h_p0_05.yaml: 064264573c85ae9282e14530e2df22ba09fa6cc2e4b94f607fcc6804bc8439a5
    gait_p0_60_h_p0_05.npz: 14f0ae535e4f2f7411559daa67ce585cc0e0af02cd912dc28fdc2327bb607b62
    gait_p0_60_h_p0_05_fit.npz: 772ec1237a11b450911bb4c06fa950865300528a413962c037b62815998c61ef
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.8
  problem_key: f546da84486ab240
  stem: gait_p0_80_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 4426.404857587907
    torque: 4287.594238220179
    posture: 138.81061936772727
  solve_time_s: 2.9943037620032555
  iterations: 15
  sha256:
    gait_p0_80_h_p0_05.yaml: fe2b31d63fcddfc513388c8dc40d7ffbb8ebef571ca89778e96adf626cf6f4ca
    gait_p0_80_h_p0_05.npz: 800a476e56095866c5ca6a30af061944f877a3fe0e85ba9ee0a9f2ca6c55926c
    gait_p0_80_h_p0_05_fit.npz: 5115cc72daa41a11bd3ce98ea069ba57e6a9bbc8f3d70b8a01c25b68d6e534bb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 1.0
  problem_key: 3102dcd5323ebcd4
  stem: gait_p1_00_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s
  cost:
    total: 4608.877620586616
    torque: 4465.672915319611
    posture: 143.2047052670052
  solve_time_s: 2.18381192599918
  iterations: 13
  sha256:
    gait_p1_00_h_p0_05.yaml: b10820ea8210f88c4f4200e70c6a157838e1724c920af735fdcee37f64f8cbb3
    gait_p1_00_h_p0_05.npz: 96313479952ea9fb2af7d4c427b67b955dcbdce7a287947e8134a61be4182aa0
    gait_p1_00_h_p0_05_fit.npz: 36fc398079cc3cc8e9d53c5406c6e6bc260a46896ce322940ab3fd709d44b7a6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -1.0
  problem_key: e9a7fcf9f7ce86ca
  stem: gait_m1_00_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h +0.05 m
  cost:
    total: 4886.563114541697
    torque: 4756.722363661053
    posture: 129.84075088064372
  solve_time_s: 2.226641565001046
  iterations: 13
  sha256:
    gait_m1_00_h_p0_10.yaml: a330c1719d2e193d81a2a02c8e40305293b839d754ed02982e267cf0e86bcf03
    gait_m1_00_h_p0_10.npz: 9c80d990c45c83289a1bde888b4f1d69ec9bf79d4344b377d4af6b551dd88d43
    gait_m1_00_h_p0_10_fit.npz: ef2de8000f6f1c8911d11e5a8ba2be8cf91a0c58e28892fdbdff7de85d652551
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.8
  problem_key: f7f4412b0adeb2e1
  stem: gait_m0_80_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h +0.05 m
  cost:
    total: 4735.3959141771875
    torque: 4605.131969186839
    posture: 130.26394499034797
  solve_time_s: 1.8861932410000009
  iterations: 12
  sha256:
    gait_m0_80_h_p0_10.yaml: 5e9d442bb0ce006fba2e164b42e4466f41d14bf444e47a83ad6c98c7267ae211
    gait_m0_80_h_p0_10.npz: a2c82ac99e0fed8b4147e2c61550b01189922d8ece8364e4a7d748eb9c75cd1a
    gait_m0_80_h_p0_10_fit.npz: 4d9f40a2f3d3792ff414b7c9ff094d0d1123ca1b89f545aa0d8839009bbb42a9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.6
  problem_key: c2fa11fe01bf152f
  stem: gait_m0_60_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h +0.05 m
  cost:
    total: 4625.410643224017
    torque: 4495.5907316930525
    posture: 129.819911530964
  solve_time_s: 3.6608770270031528
  iterations: 12
  sha256:
    gait_m0_60_h_p0_10.yaml: 52d5863454417f878e66352227949cde6c3bbc81f3eb39111a0c98ed4b195410
    gait_m0_60_h_p0_10.npz: 6d570d7cf62e1b0f0da6145351925118c6c37140b70044bdab61b2eb7225b275
    gait_m0_60_h_p0_10_fit.npz: 8354fa8684b4bd138bbd56166d068a7bcb9fa1fa821d1fd229c6b452b11cadb9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.4
  problem_key: d06c5dcf7bb38d68
  stem: gait_m0_40_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h +0.05 m
  cost:
    total: 4551.014703405364
    torque: 4423.52462514851
    posture: 127.49007825685466
  solve_time_s: 4.8750565580048715
  iterations: 16
  sha256:
    gait_m0_40_h_p0_10.yaml: 51d1c422a022294abe47249ff9d896ffe0c9555f1c24daa3dec2ab687ac71c18
    gait_m0_40_h_p0_10.npz: e56a3908268ad5edb4755cc3de74f81ee9a5ebe25c432c592debe213ecddc292
    gait_m0_40_h_p0_10_fit.npz: d6b7ea8b52c35b694e10c20b49d711fd22c40ac589547ef11b1aac13e765872f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.2
  problem_key: 11c949893ea422c5
  stem: gait_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h +0.05 m
  cost:
    total: 4528.642113935981
    torque: 4431.684763336076
    posture: 96.95735059990493
  solve_time_s: 2.134720781003125
  iterations: 12
  sha256:
    gait_m0_20_h_p0_10.yaml: 03004aee61f48b10a8d3649946917bae33f1ebefafaab5c744c05db6d4de279f
    gait_m0_20_h_p0_10.npz: 80aba0312f9fe2b2aa9eb6f9a2f2c8b04e089e5c1ba861248437445c518760fb
    gait_m0_20_h_p0_10_fit.npz: dfcd464be95be9663031a29b389d8a88448f2b126cc1cc4ab4aa97e17bebe25d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.0
  problem_key: f34ac25bed0daf5e
  stem: gait_p0_00_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h +0.05 m
  cost:
    total: 4540.638380312803
    torque: 4454.008178146002
    posture: 86.63020216680034
  solve_time_s: 1.4366332790013985
  iterations: 11
  sha256:
    gait_p0_00_h_p0_10.yaml: f753213361fe8b31c408aeffef2f823a332a168293c38ff6efd4a72dbaded7a7
    gait_p0_00_h_p0_10.npz: 64cd27ef001eca9b04b20ddbf3cbac850a46d11a324c2397329939848a6b9496
    gait_p0_00_h_p0_10_fit.npz: 42e8cacdb67206110bd76e6f6236a0b6add8d28b15845842252c9774b2d65d80
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.2
  problem_key: 9077e2b1006da6a7
  stem: gait_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h +0.05 m
  cost:
    total: 4556.844467274827
    torque: 4458.418031057219
    posture: 98.42643621760845
  solve_time_s: 1.6790663689971552
  iterations: 12
  sha256:
    gait_p0_20_h_p0_10.yaml: bc19495f444a559c1f16fa78721a0d716a0b8b3df93135cbd7269933bbe54931
    gait_p0_20_h_p0_10.npz: 56e1f544163e22a6b5791db98ddb58f481f118733da99b98d63c9e5b9a053c5d
    gait_p0_20_h_p0_10_fit.npz: b973aaa150a3d6a9fa633ef14501c5e9c9e923396d7b46413b2de09f40639ffc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 2a161a958c8df7bf
  stem: gait_p0_40_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h +0.05 m
  cost:
    total: 4605.0675765831
    torque: 4471.400485187574
    posture: 133.66709139552577
  solve_time_s: 2.5462884359949385
  iterations: 15
  sha256:
    gait_p0_40_h_p0_10.yaml: da1375fe8ef7a7423e9ec4e11f6ed51dccee16902bcbfeb42795cdac192ba7f4
    gait_p0_40_h_p0_10.npz: 93a824695b3a2ab5b0bf46c92403ad90febe7859c8fe33dd15124d43dcc376c3
    gait_p0_40_h_p0_10_fit.npz: 2961846cc10470eb50df479fb5f004c530c4afce9e6588534b0a922f2f6398f7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.6
  problem_key: 0ac12b3241c4adf2
  stem: gait_p0_60_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h +0.05 m
  cost:
    total: 4709.570974695397
    torque: 4569.207464246617
    posture: 140.36351044877992
  solve_time_s: 2.2962208969984204
  iterations: 12
  sha256:
    gait_p0_60_h_p0_10.yaml: 54562d7fd24f4ee868a6b92aad7b4457b512e592288c2fb866279c221f080d20
    gait_p0_60_h_p0_10.npz: dca6621d1376569f25d8f86b8194c67e16547234b1a1a7d7db5c7edfc1a4d309
    gait_p0_60_h_p0_10_fit.npz: ef86b3ede386f9f5478708cb747372f802967f79c58f1c7e73cb55f156a4bc08
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.8
  problem_key: 21169c0ed5da4c63
  stem: gait_p0_80_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h +0.05 m
  cost:
    total: 4852.131885996429
    torque: 4706.998384539867
    posture: 145.13350145656221
  solve_time_s: 1.779892906997702
  iterations: 14
  sha256:
    gait_p0_80_h_p0_10.yaml: 8410ecfe7e5b46d54cfec8faeefdd1904daec5490c9cce30bce4432a0c519ebf
    gait_p0_80_h_p0_10.npz: 5798ee30dc94c39ba14fe08f2af988560fbb7d6c1f235d978da3ee86ce9457e2
    gait_p0_80_h_p0_10_fit.npz: 72918203540aa211191294d573db0f4764d6f5b5ef63c821dbd6e2cd10e965e1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 1.0
  problem_key: d16f49dd74416dd2
  stem: gait_p1_00_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h +0.05 m
  cost:
    total: 5032.3999728027475
    torque: 4882.33327960331
    posture: 150.06669319943782
  solve_time_s: 1.6320961439996609
  iterations: 12
  sha256:
    gait_p1_00_h_p0_10.yaml: 3b382047820977d08e5a055f1769b2e40d50183828f049c834f6001050fc6c95
    gait_p1_00_h_p0_10.npz: 3fd6c0b95d24bcb11f1443e572a8e8723f595cb4d8f89abc02d6b230bf34649e
    gait_p1_00_h_p0_10_fit.npz: 658ebf811038b90bdae4f16589a666c638f1ce49f55d4f162266c1cfc78e7917
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -1.0
  problem_key: d34187e2f707b1ec
  stem: gait_m1_00_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h -0.10 m
  cost:
    total: 4533.354776316784
    torque: 4383.342124292543
    posture: 150.01265202424162
  solve_time_s: 3.2558160359985777
  iterations: 13
  sha256:
    gait_m1_00_vy_p0_10_h_m0_10.yaml: 71baaa195c2872bfd83c7ec5eb03be7e5a158b7f0a786a6e2c5265c2494d1a1b
    gait_m1_00_vy_p0_10_h_m0_10.npz: 8e054b7953af113eb9f46985e69afb77cdec9a3440f1efb20222971061533655
    gait_m1_00_vy_p0_10_h_m0_10_fit.npz: c1666c5d14f80d6933e9b2aaf15a973f4027e84c3f2ec9352854d4e733a85239
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -0.8
  problem_key: 4c0401839ca05f10
  stem: gait_m0_80_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h -0.10 m
  cost:
    total: 4395.670521277518
    torque: 4248.447093286686
    posture: 147.22342799083157
  solve_time_s: 9.036100374003581
  iterations: 12
  sha256:
    gait_m0_80_vy_p0_10_h_m0_10.yaml: 52acd1d89f38eb6bc2b4ed78904a17c129b3580a07cd3f5bd4973e74180e6c51
    gait_m0_80_vy_p0_10_h_m0_10.npz: 02df377a33acdb758367d4ad00a067017a2ce0d5aa19ad27a8aa3000b2aa6dea
    gait_m0_80_vy_p0_10_h_m0_10_fit.npz: 24ee1a42825b7f4fefcbe99486527308e771c3447c2cb977de866b91926e6ce9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -0.6
  problem_key: 0baaed78740669d7
  stem: gait_m0_60_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h -0.10 m
  cost:
    total: 4305.322931203263
    torque: 4161.442549063357
    posture: 143.8803821399068
  solve_time_s: 3.406950999997207
  iterations: 14
  sha256:
    gait_m0_60_vy_p0_10_h_m0_10.yaml: 19740f419cff7d6ab0ca234884fcfae478e02e9937dcf72c181fde57b4e83d22
    gait_m0_60_vy_p0_10_h_m0_10.npz: 5c2421d2987101a80c8b164511cdb7ea12a0328e544c724ed2fbc9c37a34883d
    gait_m0_60_vy_p0_10_h_m0_10_fit.npz: 7b20521cd9a16f969e4d3273a6432c64d47083b053d33cd464c42ff7125ba41c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -0.4
  problem_key: b78fa8502165017d
  stem: gait_m0_40_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h -0.10 m
  cost:
    total: 4258.316714054392
    torque: 4141.114654838522
    posture: 117.20205921587028
  solve_time_s: 6.810134254999866
  iterations: 17
  sha256:
    gait_m0_40_vy_p0_10_h_m0_10.yaml: 41497f9ef8cec1ac6af29a5fcfd9de21b301db36f58ccfe29221c00543bf3df0
    gait_m0_40_vy_p0_10_h_m0_10.npz: 11249415b463b959ed336befdd51eeea5711c09e74ee0e91adf88fb5cc489fb2
    gait_m0_40_vy_p0_10_h_m0_10_fit.npz: be6c03a0fccafe5e973260369ce0353fc810597b155c9903299d295f76f063ce
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -0.2
  problem_key: d3cadb5bd8eed455
  stem: gait_m0_20_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h -0.10 m
  cost:
    total: 4298.309823966676
    torque: 4219.947025445685
    posture: 78.36279852099018
  solve_time_s: 5.210552705000737
  iterations: 14
  sha256:
    gait_m0_20_vy_p0_10_h_m0_10.yaml: a4dcc989583f5ff1acd16168b18bd7c6b34ed9504986b7306d45d829f00ec56e
    gait_m0_20_vy_p0_10_h_m0_10.npz: 8dc2bf4bb1d09a0253315675ba8f6ae10a1bc121ffe09531d3a9135f16f62120
    gait_m0_20_vy_p0_10_h_m0_10_fit.npz: f5bb5affaef3387a67699ec50e0c49ba2635b1e0f14fd4542abdc3e0024a76c8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.0
  problem_key: e3e5a492acb4e724
  stem: gait_p0_00_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h -0.10 m
  cost:
    total: 4335.254870968205
    torque: 4261.7779998385995
    posture: 73.4768711296049
  solve_time_s: 6.149744075999479
  iterations: 13
  sha256:
    gait_p0_00_vy_p0_10_h_m0_10.yaml: cd3b60706805211d3546eb9ae0a9839e90f3562ecbed0e65393538ea1b501a39
    gait_p0_00_vy_p0_10_h_m0_10.npz: d04854699fd8f508e3e898ec86b34f6061925d810d1a978acaba437a72cedc66
    gait_p0_00_vy_p0_10_h_m0_10_fit.npz: 2e99cd4d23da89b87758f81de294bc52cae9cae6de53be7962ce0c654e8ff012
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.2
  problem_key: ba53aee1b55a2219
  stem: gait_p0_20_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h -0.10 m
  cost:
    total: 4353.436923070278
    torque: 4274.292025110264
    posture: 79.14489796001422
  solve_time_s: 3.6739130770001793
  iterations: 15
  sha256:
    gait_p0_20_vy_p0_10_h_m0_10.yaml: 174ca5eaf0711f714f81866cbcc76be52659fb3780d9f4b4536cc90bfecb8b2c
    gait_p0_20_vy_p0_10_h_m0_10.npz: 4b2659a0eafd631b88643241427c76b1724427642efb0020726b6dcc5c7b0111
    gait_p0_20_vy_p0_10_h_m0_10_fit.npz: f46bf99f47246621988d88d1213838ca8ca02d4941bf88306b5f866cb4c80a9f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 4f872ef57a053e37
  stem: gait_p0_40_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h -0.10 m
  cost:
    total: 4369.180027566899
    torque: 4251.969571905623
    posture: 117.21045566127628
  solve_time_s: 5.4952157709994935
  iterations: 18
  sha256:
    gait_p0_40_vy_p0_10_h_m0_10.yaml: fdc22f1eccd838de69776fcfd322d713c62e415d1a4febd056b3710634e6013d
    gait_p0_40_vy_p0_10_h_m0_10.npz: 58635e726393ba5ecd5052d83c4cd54893b60766fc3eecd1386fbdbe8712f1d2
    gait_p0_40_vy_p0_10_h_m0_10_fit.npz: e863e760be255db9d847cda49212303cc47dd3e9117d7eb8900f35660dd613e8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.6
  problem_key: c7ee127b19353929
  stem: gait_p0_60_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h -0.10 m
  cost:
    total: 4469.716959929965
    torque: 4329.174256482646
    posture: 140.54270344731907
  solve_time_s: 5.417887937001069
  iterations: 17
  sha256:
    gait_p0_60_vy_p0_10_h_m0_10.yaml: b02592d4f914879ba43ac22e628c3d8fb6a3c60c0f1b1d8f55edd8d27ffdd527
    gait_p0_60_vy_p0_10_h_m0_10.npz: 796f20ec972248dbe54e31688ea2ddedbfda0068da5fbc4c64939bad9c8b7750
    gait_p0_60_vy_p0_10_h_m0_10_fit.npz: 371353579c88a454a9289e2ad2a749628658a50a838317802df04336c371e111
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.8
  problem_key: 7f52faeee7d2fd36
  stem: gait_p0_80_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h -0.10 m
  cost:
    total: 4607.11198319428
    torque: 4464.329764484528
    posture: 142.78221870975213
  solve_time_s: 3.074259715001972
  iterations: 12
  sha256:
    gait_p0_80_vy_p0_10_h_m0_10.yaml: 85e25edc9bc3c1a6a51dadb0d5591b4954d5f40ebe3e905cb64944103d238090
    gait_p0_80_vy_p0_10_h_m0_10.npz: b2e8a74364e76b374d93535e0d919fbfb7a5b1ce7fef402c6a4cc1b0fea69f3a
    gait_p0_80_vy_p0_10_h_m0_10_fit.npz: d9b6dbe77ee83e2c9d07c99e236a1307e3930222772c0141709fd9fe5c2daced
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 1.0
  problem_key: ec1449b9f66ff449
  stem: gait_p1_00_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h -0.10 m
  cost:
    total: 4774.173305127036
    torque: 4629.907614069869
    posture: 144.26569105716698
  solve_time_s: 3.097648641996784
  iterations: 13
  sha256:
    gait_p1_00_vy_p0_10_h_m0_10.yaml: ea9029c80c4c22b5ecb553bc3ebf31967806d263bdf4bc4b9dea2aaa7b9f3e80
    gait_p1_00_vy_p0_10_h_m0_10.npz: 40d5e6e47b42b390dd2bf4d19e79541c46288f66452028566b59a0e4a124b938
    gait_p1_00_vy_p0_10_h_m0_10_fit.npz: 78a08b77bc23fedd1cd103c0464fa4d708a9cd12b3c260b1c1bda7718c35f916
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -1.0
  problem_key: 6a536af9ca97169c
  stem: gait_m1_00_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h -0.05 m
  cost:
    total: 4271.262427480574
    torque: 4128.936360375743
    posture: 142.32606710483057
  solve_time_s: 3.4562758529937128
  iterations: 14
  sha256:
    gait_m1_00_vy_p0_10_h_m0_05.yaml: db9a045368d90c1eb3fec24f993477c0ed68d56331d07594e2ab8e21458e54ae
    gait_m1_00_vy_p0_10_h_m0_05.npz: 7be4f7b600ff82938059a179248450de98d4d632e63207591e98571bbf57e910
    gait_m1_00_vy_p0_10_h_m0_05_fit.npz: 86ba725f183b102d70990c429f85fde1f60d3a408690e7a4ef53fa6b4ffb9a03
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -0.8
  problem_key: 6614439aa4efe32b
  stem: gait_m0_80_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h -0.05 m
  cost:
    total: 4128.497234207713
    torque: 3988.5345331908266
    posture: 139.9627010168864
  solve_time_s: 8.164006298000459
  iterations: 14
  sha256:
    gait_m0_80_vy_p0_10_h_m0_05.yaml: 53558377cb73776a5c5d7a846d0c68408f2de8f27e8b25c3d093f29ad75f2109
    gait_m0_80_vy_p0_10_h_m0_05.npz: 0ee71455fbbfe2ed88f9e48176ea32ac3490c8208f3ce098c092b13a6361b54a
    gait_m0_80_vy_p0_10_h_m0_05_fit.npz: e459e059838be98f7401e4a17cdf132c1c09c1845aeabef5a57e5a4bbb976a5a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -0.6
  problem_key: 1d3764226b8d779a
  stem: gait_m0_60_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h -0.05 m
  cost:
    total: 4031.9113152093387
    torque: 3894.759331405485
    posture: 137.1519838038531
  solve_time_s: 3.5965936289940146
  iterations: 14
  sha256:
    gait_m0_60_vy_p0_10_h_m0_05.yaml: b68bbbbdb17c66f01db364dd25e21490dbb4a6537e310eded0c997a035415765
    gait_m0_60_vy_p0_10_h_m0_05.npz: d1af2fa3542cc6ce3990d673448fec980098403a67a239d07267a38df932ac42
    gait_m0_60_vy_p0_10_h_m0_05_fit.npz: 2c136160bac8c2b04529874dca64d1e639332723e0fc67583214c707e1d7eba9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -0.4
  problem_key: 64443bc94567a3a2
  stem: gait_m0_40_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h -0.05 m
  cost:
    total: 3978.9172820935173
    torque: 3867.206644762222
    posture: 111.7106373312956
  solve_time_s: 11.551435023997328
  iterations: 17
  sha256:
    gait_m0_40_vy_p0_10_h_m0_05.yaml: 82051102a3d0a3da1026a4e814af9f58d57d1b0cc4bd1cc1479b519202d6bed5
    gait_m0_40_vy_p0_10_h_m0_05.npz: d282071a4fea77fe73e5cd21113e8d673e62665a39a8fbc4ba6aefabaf5dc049
    gait_m0_40_vy_p0_10_h_m0_05_fit.npz: a710dacc0922dfe1edacc74d1d7fa8ddb98a1cb6311cd347569f3a3e0a661228
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -0.2
  problem_key: df92ad1503808a07
  stem: gait_m0_20_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h -0.05 m
  cost:
    total: 4013.4134662444467
    torque: 3938.778679258675
    posture: 74.63478698577163
  solve_time_s: 7.389389399002539
  iterations: 14
  sha256:
    gait_m0_20_vy_p0_10_h_m0_05.yaml: eab1359feeafe73bea8c0099f0bafc645d90c7076b88065f87eb90866405eaf9
    gait_m0_20_vy_p0_10_h_m0_05.npz: 75900ef17fc51b6a39f47cd967e27c3dde25e8da906a148f13fe06106f85600e
    gait_m0_20_vy_p0_10_h_m0_05_fit.npz: dd0ce6b0712725641c5c46f2800eed9c32732cefb3d499a54eeca057505bd5b7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.0
  problem_key: dc8ee018b1d6eebe
  stem: gait_p0_00_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h -0.05 m
  cost:
    total: 4045.2596684949876
    torque: 3974.919263082643
    posture: 70.34040541234512
  solve_time_s: 7.14829133299645
  iterations: 13
  sha256:
    gait_p0_00_vy_p0_10_h_m0_05.yaml: 72a0de69cc22735acb7e56d6d29b5fca1f023aadae17c3da518e5dd771b68300
    gait_p0_00_vy_p0_10_h_m0_05.npz: 39c7cbe5f661d7fed55fc460147ac77c8efd5ea3547e9d0ab16c85ffb9ecd857
    gait_p0_00_vy_p0_10_h_m0_05_fit.npz: b4a8c48fc68f5df8842e1ead4724b70c6ad2d52066e0064ec157057ec40e79cc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.2
  problem_key: cdddc7f75f3460ff
  stem: gait_p0_20_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h -0.05 m
  cost:
    total: 4059.109893105371
    torque: 3982.6824095439815
    posture: 76.42748356138975
  solve_time_s: 3.712318227997457
  iterations: 13
  sha256:
    gait_p0_20_vy_p0_10_h_m0_05.yaml: a880b41f74a18fb274908de3d5535436aecceadcb43382b190d756a1b0e4466d
    gait_p0_20_vy_p0_10_h_m0_05.npz: 962ee666719c6163f4d913a33465237b88c6df7d751b3c1b4a7189152ef8ac50
    gait_p0_20_vy_p0_10_h_m0_05_fit.npz: 4a096cc9cb8d223aa0e15e8bacfe8ac2e9e53a447db298fbfaa86e303e9ed8c7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 0a921961f798cfa1
  stem: gait_p0_40_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h -0.05 m
  cost:
    total: 4070.3650045196614
    torque: 3956.234372839946
    posture: 114.13063167971526
  solve_time_s: 4.753639441994892
  iterations: 16
  sha256:
    gait_p0_40_vy_p0_10_h_m0_05.yaml: 669055150ac623dcda26013ea1b72cef5a9f65c57b9f6c1fb1f50643a5257f3b
    gait_p0_40_vy_p0_10_h_m0_05.npz: 904f54afa6d3fb449c4b40ef8c803ab1c38c686370c4a67adedadc0612c1c6f4
    gait_p0_40_vy_p0_10_h_m0_05_fit.npz: bd580994874358345e98383d94912f45da66c4978b448261c7bb5970455b577f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.6
  problem_key: 7764fb122e665f5c
  stem: gait_p0_60_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h -0.05 m
  cost:
    total: 4167.362049886466
    torque: 4028.8629376970935
    posture: 138.49911218937308
  solve_time_s: 3.5065983570020762
  iterations: 13
  sha256:
    gait_p0_60_vy_p0_10_h_m0_05.yaml: 7e184067614d970516041112fa63cb518be13a2141737f4d8896597841d3c4ff
    gait_p0_60_vy_p0_10_h_m0_05.npz: c3ec71c0cb4d1a4c9181302c76b144392515f52c22bfe7af002b2fc35f57c4ec
    gait_p0_60_vy_p0_10_h_m0_05_fit.npz: e44a77014f2492bc4b4ceeffff352451a943972249506be2dcb1669a1df7ba44
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.8
  problem_key: 90608781d5e5f536
  stem: gait_p0_80_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h -0.05 m
  cost:
    total: 4302.878061612415
    torque: 4161.462936548447
    posture: 141.41512506396825
  solve_time_s: 2.904219521995401
  iterations: 12
  sha256:
    gait_p0_80_vy_p0_10_h_m0_05.yaml: 8f6398fef0cbc5f620a55ead1070aca8f4545d0d20bfc97aa780fc1ed8f9c18f
    gait_p0_80_vy_p0_10_h_m0_05.npz: 43357391f247dcfa5ab8f7dcb36791f1d0305730ef2a5b3bf91a7d7a76139261
    gait_p0_80_vy_p0_10_h_m0_05_fit.npz: aceac80d5b6490c622fead9e0c66dfe59621bc8b275ccd1cae2a02100a621d3c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 1.0
  problem_key: 21f2dd555de8f293
  stem: gait_p1_00_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h -0.05 m
  cost:
    total: 4469.117689089779
    torque: 4325.671353171323
    posture: 143.44633591845573
  solve_time_s: 3.633486433995131
  iterations: 14
  sha256:
    gait_p1_00_vy_p0_10_h_m0_05.yaml: cc00165f7be2aa066ad56d100285ae054de4c68d0992185270cc80ba45c6520c
    gait_p1_00_vy_p0_10_h_m0_05.npz: d41c563c14d2693c9eee3480542dca0ebc9732ecd48384904f59e500788d6277
    gait_p1_00_vy_p0_10_h_m0_05_fit.npz: d205a70e164974e0db65ffb809963f92be630f1bdc23dfb80ff6200a0fc0d34e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -1.0
  problem_key: 55bc99087c56ea28
  stem: gait_m1_00_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s
  cost:
    total: 4037.958948515058
    torque: 3902.073932846105
    posture: 135.88501566895297
  solve_time_s: 3.1214869120012736
  iterations: 13
  sha256:
    gait_m1_00_vy_p0_10.yaml: 6b209dafef3a06695687683c874ebae18bfe64863bba244480bf057fbd085ad1
    gait_m1_00_vy_p0_10.npz: 46259fbcc1e9421fce7e12488aaa85257591dadf96788bdfae4899c37202009c
    gait_m1_00_vy_p0_10_fit.npz: b57aec278146de01a3573549a042a64bf39e7b818275bbf5559ffdcd857f7102
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -0.8
  problem_key: 7bea901fab0620ef
  stem: gait_m0_80_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 3878.04006632638
    torque: 3742.298489482146
    posture: 135.74157684423406
  solve_time_s: 6.764891880004143
  iterations: 14
  sha256:
    gait_m0_80_vy_p0_10.yaml: 7d15336a87285355c4514b80676ee88c733271aae9dc381be6a918ff1d7d3186
    gait_m0_80_vy_p0_10.npz: 9e413fcc65494f016db80ec7bec9da384d52a5c0f8fb3c8d23abed01500a5834
    gait_m0_80_vy_p0_10_fit.npz: ae895865613f05e75802fd68f9b5ad72e0b237901724b538a4106492b292fe85
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -0.6
  problem_key: 37d9b43f6a5a90d0
  stem: gait_m0_60_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 3762.519452213529
    torque: 3629.5005938767054
    posture: 133.01885833682354
  solve_time_s: 4.620683393004583
  iterations: 17
  sha256:
    gait_m0_60_vy_p0_10.yaml: 3dcc74580b91fb6b577db8b082c33ad98d6d996c1b9e96d91cfe4d7c797a9c76
    gait_m0_60_vy_p0_10.npz: 025c4d0ba054ee20321030815e87a40eadd22f52d1aee0f33fc311b1921049d8
    gait_m0_60_vy_p0_10_fit.npz: b96b031a5cb0859e7f37c1e275140601eeec4e9b74d2d7a500e4f381a25f1cef
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -0.4
  problem_key: 126caa6f77e8647f
  stem: gait_m0_40_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 3698.286832843089
    torque: 3593.5200519290347
    posture: 104.76678091405452
  solve_time_s: 8.887204588994791
  iterations: 17
  sha256:
    gait_m0_40_vy_p0_10.yaml: 3b6a8a38af2bdb93027708059e4502a96c5234c6a4ed704261f851cb035b4432
    gait_m0_40_vy_p0_10.npz: 5b1ed0e4787d63b788c71e7d58c433182336d7f0037df8ecf61b7e15d38a5b32
    gait_m0_40_vy_p0_10_fit.npz: 7f9a19fce94d53ebf8a2bc7b6869f9d699e17129b40994e4b0b8b2314ffbb587
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -0.2
  problem_key: 37818c1f36fd7a17
  stem: gait_m0_20_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 3727.4845602359774
    torque: 3661.1014976571523
    posture: 66.38306257882488
  solve_time_s: 10.061506555997767
  iterations: 17
  sha256:
    gait_m0_20_vy_p0_10.yaml: ad1d150d37a1ba73eab824e2cec76112be977724813054ed3b50fb3059f74182
    gait_m0_20_vy_p0_10.npz: 74073c30501db4c21e067c8f19a830f059ff6702970df9eb1fb90dae32ed3421
    gait_m0_20_vy_p0_10_fit.npz: b22e474047a629b9ed2338f8e1f237c6d7ccd640b76b937a398338bc6be10b6e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.0
  problem_key: 3d09e3bc62cbbaf0
  stem: gait_p0_00_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3753.100737337564
    torque: 3691.935078683899
    posture: 61.165658653665
  solve_time_s: 9.125022353000531
  iterations: 19
  sha256:
    gait_p0_00_vy_p0_10.yaml: 14e4556093b2679fbb0193ff5cdbfe925143a8375170acf789338189f121c6fd
    gait_p0_00_vy_p0_10.npz: 3535cebb4d3f0b0edc15429d4ba7bb9d0f09a96df9cd8634eb5a519ddb6d5ec9
    gait_p0_00_vy_p0_10_fit.npz: 14b10db79ca7e5a0461cd325c3aea4464ef05d7cf59688d94f0c838fac83de32
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.2
  problem_key: d9f2dd944c2c41f9
  stem: gait_p0_20_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 3758.0432996726895
    torque: 3691.1914908566655
    posture: 66.85180881602432
  solve_time_s: 4.115972530998988
  iterations: 16
  sha256:
    gait_p0_20_vy_p0_10.yaml: de242e29ca6d6ff446288cb7c96c497c6dae22dbd5f53fe359c45dc3b801efe5
    gait_p0_20_vy_p0_10.npz: 067f076362672dadfd17707e74aef73662d2cffbeedc212f34466ec5548efca1
    gait_p0_20_vy_p0_10_fit.npz: f18583277fa508a15ea32f1675326a29c85f3b5d60ef66415aca056df156cfcf
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 8e3e4775957b7643
  stem: gait_p0_40_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 3758.7536988338243
    torque: 3654.4693947594133
    posture: 104.28430407441044
  solve_time_s: 4.108006830996601
  iterations: 18
  sha256:
    gait_p0_40_vy_p0_10.yaml: e9b9a595e1534d633a333818203d1e313ae37d31aa19fc0394aabeb83a4de601
    gait_p0_40_vy_p0_10.npz: adb58334eb7cb0f5d3b0aa3c9f668aad3cf4e24121d4faaefb81587ce2abdb39
    gait_p0_40_vy_p0_10_fit.npz: 63a804a5b7f81c9666ee8b736c41c9e677013ea43cac489169f32581cf9bd426
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.6
  problem_key: 433218691ed3f047
  stem: gait_p0_60_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 3853.940980449617
    torque: 3721.8592839898174
    posture: 132.08169645980007
  solve_time_s: 3.7302481480001006
  iterations: 16
  sha256:
    gait_p0_60_vy_p0_10.yaml: 94c7b0b4ccbee82572bc7081da650d7034538bcd7503d61c5dc0d2eaa7e12d11
    gait_p0_60_vy_p0_10.npz: caf3f97827b3b2ff5a86abc474831b596d083ec065e332af2359b8a06de3ce61
    gait_p0_60_vy_p0_10_fit.npz: 69b6ab5c212ecaf6da2a5993347576379234a35c105f2243d3f601c4a51e6f88
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.8
  problem_key: f01558dc9823f51d
  stem: gait_p0_80_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 4002.7832636186204
    torque: 3866.4501591899134
    posture: 136.3331044287069
  solve_time_s: 3.3516304129952914
  iterations: 14
  sha256:
    gait_p0_80_vy_p0_10.yaml: 5e4e650e2bb243a44af1fc94db1c2997015b59d46faab086c1edb758c0daafe3
    gait_p0_80_vy_p0_10.npz: a85dadb574eb75a81a429f24d7fb0b095d71ad43e260efbdaaf95f0bb0d059af
    gait_p0_80_vy_p0_10_fit.npz: 9d073cea8d5c6085d54aea3b1e5a61a83f52834dd0e0a1ca2c875461cc8a33ee
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 1.0
  problem_key: 7d42e27f8df358b7
  stem: gait_p1_00_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s
  cost:
    total: 4190.89870900405
    torque: 4050.4139630966183
    posture: 140.4847459074312
  solve_time_s: 2.6190563779964577
  iterations: 11
  sha256:
    gait_p1_00_vy_p0_10.yaml: 2098be335db4ea51fcd0f37a42c1c0cb12fbbc4b557f8974b860b4d7fc7b5bbb
    gait_p1_00_vy_p0_10.npz: 588c2a9f8af9796dbab42158952e8902eeeb0c3cbef9dfbe585e780a4ca1a478
    gait_p1_00_vy_p0_10_fit.npz: ef721c2d3f354d6db6e8464a76970170007fcb0ff0f5031c3492ce0ca475afa0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -1.0
  problem_key: 92ea92cd7e755236
  stem: gait_m1_00_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h +0.05 m
  cost:
    total: 4477.107144952851
    torque: 4341.705589867319
    posture: 135.40155508553147
  solve_time_s: 5.084197506002965
  iterations: 13
  sha256:
    gait_m1_00_vy_p0_10_h_p0_05.yaml: 52d48641c6207ae3731edf3fc16980e75c80c79ecd500092663f227847d94b6a
    gait_m1_00_vy_p0_10_h_p0_05.npz: a3a630e45f46cd8d1d5311943f1bec4050c867677f3105af597ec9e9344123b0
    gait_m1_00_vy_p0_10_h_p0_05_fit.npz: c1c4f4e5073d0bbee3d30a6c91fcac369e0438b662d6515fc218c18386abac1f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.8
  problem_key: 3f8b2bc1792204a2
  stem: gait_m0_80_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h +0.05 m
  cost:
    total: 4322.441424510933
    torque: 4187.029932687608
    posture: 135.4114918233249
  solve_time_s: 6.624019943999883
  iterations: 13
  sha256:
    gait_m0_80_vy_p0_10_h_p0_05.yaml: 715339917b1c3784000ec861cf578585cb2a1f279c97db001bf7df390776588f
    gait_m0_80_vy_p0_10_h_p0_05.npz: 1854b85aff8ace478a75e554dbe1bf382e7c5ff8fb716b84368e2043a7b42160
    gait_m0_80_vy_p0_10_h_p0_05_fit.npz: 3275116e456beeb9d4e6eaf948da6df42c868a1335f62120789aea4d5774e09d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.6
  problem_key: 5a637ee6006a2236
  stem: gait_m0_60_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h +0.05 m
  cost:
    total: 4210.351482789083
    torque: 4076.6735372914954
    posture: 133.67794549758776
  solve_time_s: 6.193188669996744
  iterations: 13
  sha256:
    gait_m0_60_vy_p0_10_h_p0_05.yaml: 4cac2fb90d505e9ed87bfc60c4d7b56c7f4704b87c45993e79b9d37c706a48ae
    gait_m0_60_vy_p0_10_h_p0_05.npz: 7a877f6384cd8a441e49a9bff494823d2c9ae73aecdf5d5343f20d231c4c6541
    gait_m0_60_vy_p0_10_h_p0_05_fit.npz: 6531ef0bede10aecac7214396ab03e5c54728c4367d736d16b6dde6242fe0902
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.4
  problem_key: 99367836a8fa0b72
  stem: gait_m0_40_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h +0.05 m
  cost:
    total: 4140.133334867158
    torque: 4026.8991085874068
    posture: 113.23422627975074
  solve_time_s: 8.433157551000477
  iterations: 17
  sha256:
    gait_m0_40_vy_p0_10_h_p0_05.yaml: 25c498cca3c5f9473f2905099e1169d9b0bfc6b073bab54d7557895d0debac10
    gait_m0_40_vy_p0_10_h_p0_05.npz: f9586b6e99037c3e34eb645e5bbf9e675f7cda6aacae937ae5e086dc775b609d
    gait_m0_40_vy_p0_10_h_p0_05_fit.npz: fc17277809401e066e1d8a8d579444b2cec32b843e1769a6d4857385d59fbfde
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.2
  problem_key: 41645ffbf516258e
  stem: gait_m0_20_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h +0.05 m
  cost:
    total: 4156.871945604968
    torque: 4081.144401092086
    posture: 75.72754451288094
  solve_time_s: 6.514877478999551
  iterations: 14
  sha256:
    gait_m0_20_vy_p0_10_h_p0_05.yaml: 8bd563ef57cc42caf2650a80f7a75717740bf843495f31d43d3f1c4253508093
    gait_m0_20_vy_p0_10_h_p0_05.npz: eb5c7d9cf755ea2cb65f4bdff250ccf050458c7e43c733e918f55fdf0437bb1a
    gait_m0_20_vy_p0_10_h_p0_05_fit.npz: 91439db70d94e6975d59cf893ea2118033ebf7d0c43d26a73611c0345bebc06b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.0
  problem_key: a408da5552bb0461
  stem: gait_p0_00_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h +0.05 m
  cost:
    total: 4177.434835797047
    torque: 4106.947189927375
    posture: 70.48764586967211
  solve_time_s: 6.212565811998502
  iterations: 14
  sha256:
    gait_p0_00_vy_p0_10_h_p0_05.yaml: 2661a0155dbe733432235f3ae1fac48da18d3e4be79a6e73da10e2d983bf6996
    gait_p0_00_vy_p0_10_h_p0_05.npz: 8355070abe9e0d2a80a58599bfa1e74d88790cff933fcbfc70635192a5312355
    gait_p0_00_vy_p0_10_h_p0_05_fit.npz: 0ebef592244ba56459ca25613c1fb508cd58deb105c0ab69ea3828638c9d49da
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.2
  problem_key: 202ab74c4bf82990
  stem: gait_p0_20_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h +0.05 m
  cost:
    total: 4184.665995923899
    torque: 4108.525665201365
    posture: 76.1403307225329
  solve_time_s: 3.6861660089998622
  iterations: 13
  sha256:
    gait_p0_20_vy_p0_10_h_p0_05.yaml: 871fa2df0a46f9ff7a113ce49e6c2a5b332a58f25e8f90f304adfc29e95a1583
    gait_p0_20_vy_p0_10_h_p0_05.npz: e28706b59e8693222942abbcfa91daf74fc4451a0d51dcda5a09217a2ab2ecad
    gait_p0_20_vy_p0_10_h_p0_05_fit.npz: ca6f5fab2dd66f74dcf4f21fbc289ec812c56cb0c882d9f5b1833c50f6fdf853
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 4af0bdb8f6247f32
  stem: gait_p0_40_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h +0.05 m
  cost:
    total: 4194.997911059985
    torque: 4080.2142044534917
    posture: 114.7837066064932
  solve_time_s: 3.933291219000239
  iterations: 15
  sha256:
    gait_p0_40_vy_p0_10_h_p0_05.yaml: 8fd1b950562aca1f984f297c5e6c5c43015ad1d2211330300081bab107be6fb8
    gait_p0_40_vy_p0_10_h_p0_05.npz: a901a1b95f34b3d31dc3bb44a778259be172d5863ea3a70966d5d0438925146b
    gait_p0_40_vy_p0_10_h_p0_05_fit.npz: 8334fddca9777f7df1f0dc907b29dc61dfb44faf7d92b9a80442aedcb2ce5132
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.6
  problem_key: 4e2468c5ef9403bc
  stem: gait_p0_60_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h +0.05 m
  cost:
    total: 4293.529312914647
    torque: 4155.044456389565
    posture: 138.48485652508202
  solve_time_s: 4.312752295998507
  iterations: 15
  sha256:
    gait_p0_60_vy_p0_10_h_p0_05.yaml: d2f7d8b282bfe353b0ba0507908ed920bc90007796c4472aca03908bce190c67
    gait_p0_60_vy_p0_10_h_p0_05.npz: a2cec525c0c868d57fc193159016823b4afa0926ce2ca1ab7e2ee0aee9ae21c6
    gait_p0_60_vy_p0_10_h_p0_05_fit.npz: 44e15a0018ad06ff7b1c3fa0fb8dde210a0bbf87f36b72a95b762e932c484a4c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.8
  problem_key: 956c73c70a5a098a
  stem: gait_p0_80_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h +0.05 m
  cost:
    total: 4436.869069796721
    torque: 4293.582700024839
    posture: 143.28636977188222
  solve_time_s: 3.105454391996318
  iterations: 13
  sha256:
    gait_p0_80_vy_p0_10_h_p0_05.yaml: f0af118b514ed130dc7f3d99c64e34bebbde141154109eaaff1c3a6a8fee6291
    gait_p0_80_vy_p0_10_h_p0_05.npz: 0612981e6faef0a94d04c5da144200503d7356712a909424aa41e75cbfae48ce
    gait_p0_80_vy_p0_10_h_p0_05_fit.npz: 72d36444a851bfccccde6e089f12c914d5514de18407ebf8c977c14b27333564
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 1.0
  problem_key: cc44125bf0eb5fcc
  stem: gait_p1_00_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h +0.05 m
  cost:
    total: 4618.800829121292
    torque: 4470.786490825738
    posture: 148.01433829555424
  solve_time_s: 2.8762941060049343
  iterations: 12
  sha256:
    gait_p1_00_vy_p0_10_h_p0_05.yaml: 9aa99e30dd1c98051c0938a3ae37c7e9176ebf65f6775d33f1ad5f573cf73fb2
    gait_p1_00_vy_p0_10_h_p0_05.npz: 64c87cac6ee8fe286bd5bc0a2815fb1751cba71ea7a2ac7db5c95740eaa174b1
    gait_p1_00_vy_p0_10_h_p0_05_fit.npz: 6186aa4bc5c91385d24ffa2e8119136b405e62186f80735270ad414e8e4349c5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -1.0
  problem_key: 4365d6484afe2f86
  stem: gait_m1_00_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h +0.10 m
  cost:
    total: 4896.0980930742335
    torque: 4761.470426864462
    posture: 134.62766620977175
  solve_time_s: 7.2230523219986935
  iterations: 13
  sha256:
    gait_m1_00_vy_p0_10_h_p0_10.yaml: f16a251d50112d50d0af10982756fac865b468e82576238fbcc30b6cf20dead3
    gait_m1_00_vy_p0_10_h_p0_10.npz: f80546188cd640353f3d6b25f07d69a27545d1ab3a1c839e3f7133a0d2480744
    gait_m1_00_vy_p0_10_h_p0_10_fit.npz: 654a09a71da3ed8d1b370000c64325881830b24476ce0cceba09d5a886cc3d99
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.8
  problem_key: ae849a9ca275d06c
  stem: gait_m0_80_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h +0.10 m
  cost:
    total: 4745.333829329838
    torque: 4610.483810871534
    posture: 134.8500184583042
  solve_time_s: 10.303920571997878
  iterations: 15
  sha256:
    gait_m0_80_vy_p0_10_h_p0_10.yaml: 67c34834b505c8662f1405c8654cffb9e31331e1bf0e1eff762da4d684a3d626
    gait_m0_80_vy_p0_10_h_p0_10.npz: dda91c705850bbdf2f26d4b1185c940113149e2efda7854be6811913627adf02
    gait_m0_80_vy_p0_10_h_p0_10_fit.npz: 81ca7c548e1edcb616301e56eb8b73ac370c399b2fc59230b029fc347f781cb5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.6
  problem_key: 20b3dbd787ddf3d8
  stem: gait_m0_60_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h +0.10 m
  cost:
    total: 4636.324380729985
    torque: 4502.461242088268
    posture: 133.8631386417166
  solve_time_s: 6.139307361001556
  iterations: 14
  sha256:
    gait_m0_60_vy_p0_10_h_p0_10.yaml: 36669e6f9b9ef57d04d9a5cfa54e43cd5ba38390a02592a187b4ce5bc457325e
    gait_m0_60_vy_p0_10_h_p0_10.npz: 98eb56650118599a53cfd70fae14e9dedf09f2647f015bc31fcc8142ef0458f9
    gait_m0_60_vy_p0_10_h_p0_10_fit.npz: 5972478fa443619c329d22cdc08665db2535b6cd75b8bd2aca1b514fe8d08399
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.4
  problem_key: bcfbe8039ea16bc2
  stem: gait_m0_40_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h +0.10 m
  cost:
    total: 4567.161606430218
    torque: 4449.661601757485
    posture: 117.50000467273264
  solve_time_s: 7.077949942002306
  iterations: 18
  sha256:
    gait_m0_40_vy_p0_10_h_p0_10.yaml: b1f0fa3779bb4dfcfa00392087e569cfb55d71e66ea79e6ad39279f3ff744b6a
    gait_m0_40_vy_p0_10_h_p0_10.npz: fedff0305c066fa27ca06d5e3a895cdb9a82a22616d50378fdcad39cb2dba4e3
    gait_m0_40_vy_p0_10_h_p0_10_fit.npz: d6ed47192dd8929e2d1ff5a65a33add5a074fbd78cbc30ec3b84c3d5e5a409b5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.2
  problem_key: 2022fcb37617b063
  stem: gait_m0_20_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h +0.10 m
  cost:
    total: 4581.535295317664
    torque: 4501.962600078357
    posture: 79.57269523930768
  solve_time_s: 7.10884862599778
  iterations: 16
  sha256:
    gait_m0_20_vy_p0_10_h_p0_10.yaml: b0c524403d604800fc3ae4fcdf7793b8e5e50a2bfc5f2e86a487f74d5d5b64e8
    gait_m0_20_vy_p0_10_h_p0_10.npz: 44e3bddbd7cf03b240a145c5594b4cb483e99dff3da8086764bb5f54ba15f1ff
    gait_m0_20_vy_p0_10_h_p0_10_fit.npz: e11c5bcfe3f607e20d3a5a7b60eecca5a4001054a93e75f44a7054a4c4f2cff1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.0
  problem_key: a98781afb47332ec
  stem: gait_p0_00_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h +0.10 m
  cost:
    total: 4602.492680402867
    torque: 4527.885549269802
    posture: 74.60713113306545
  solve_time_s: 5.270940155998687
  iterations: 15
  sha256:
    gait_p0_00_vy_p0_10_h_p0_10.yaml: 00149474ab6638509176a1fe540d23497bef7df4ef6e7b21d7ed8d78ee3f80cd
    gait_p0_00_vy_p0_10_h_p0_10.npz: 09c239a56841ad5c83ffbbbde06b0b7b3dfa87b5775109d7acbd57759c055381
    gait_p0_00_vy_p0_10_h_p0_10_fit.npz: aa7a670893e2b0d0243f9f1be21eb7fe9d5828af66fecb7e87bedfd008066966
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.2
  problem_key: a193c2cd384e1545
  stem: gait_p0_20_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h +0.10 m
  cost:
    total: 4610.62774601309
    torque: 4529.572760567786
    posture: 81.05498544530334
  solve_time_s: 3.3663509320031153
  iterations: 14
  sha256:
    gait_p0_20_vy_p0_10_h_p0_10.yaml: 1449fe5f6c3797f4a6364433ebd95ea9ea94cd25a941d4b6e22aed3b2c94d604
    gait_p0_20_vy_p0_10_h_p0_10.npz: e52d38eb16594ef4fb4e0a1122d48cc99455ef59a1afd48a5c9d64140601701e
    gait_p0_20_vy_p0_10_h_p0_10_fit.npz: 4cf392fdef4451ce91644c995bb225bfc3fd0f1cc7a19013c11c49f9138b200c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.4
  problem_key: d160e461d1f34ebd
  stem: gait_p0_40_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h +0.10 m
  cost:
    total: 4623.952921708862
    torque: 4502.052803178152
    posture: 121.9001185307095
  solve_time_s: 4.812036559000262
  iterations: 16
  sha256:
    gait_p0_40_vy_p0_10_h_p0_10.yaml: 79eba60fe1febe657d5e495431c494fce88f778d91ac8094efd1f735485aeb44
    gait_p0_40_vy_p0_10_h_p0_10.npz: f4cc11b481678da0ee772885cfeec559f0cadcd151846e0578723967a4ad628b
    gait_p0_40_vy_p0_10_h_p0_10_fit.npz: ac7077df88b295ae2f7c2335f90b5de6b2995b35fdf75d7cfe869b3f9a0deef3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.6
  problem_key: 4196129ddf4a802e
  stem: gait_p0_60_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h +0.10 m
  cost:
    total: 4721.872516309941
    torque: 4577.3854954977705
    posture: 144.48702081217084
  solve_time_s: 3.312506733003829
  iterations: 13
  sha256:
    gait_p0_60_vy_p0_10_h_p0_10.yaml: 8f50913dc112c918eebb285c53ee3f316683c66054c7a3263805b9a7e9f275ac
    gait_p0_60_vy_p0_10_h_p0_10.npz: 161e2167d79ebc8b2cace6e940b71768a86e81fb65cf779765bc280da7d0cca1
    gait_p0_60_vy_p0_10_h_p0_10_fit.npz: 5520e17858b976ab57fa990198b2117fd49ee33f0b202638c1a586e4746e96af
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.8
  problem_key: 1b6cdd43df1ad8d6
  stem: gait_p0_80_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h +0.10 m
  cost:
    total: 4863.150920044023
    torque: 4713.260952060481
    posture: 149.88996798354174
  solve_time_s: 3.1547422150033526
  iterations: 13
  sha256:
    gait_p0_80_vy_p0_10_h_p0_10.yaml: 146d825d6e07f4579d3fd66252bb7f471284271d5244bbf0e3e7e0c4bbfeb71f
    gait_p0_80_vy_p0_10_h_p0_10.npz: a340d40e423abcab9a2a84065f5e2476e9f8c60dca83731300b36e013ef8bf77
    gait_p0_80_vy_p0_10_h_p0_10_fit.npz: bff42f02ceab8996ecfbd47c1fd3eb21cf5d49c2073cafbfca21db3f833d489e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 1.0
  problem_key: 9313105971ac86fc
  stem: gait_p1_00_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h +0.10 m
  cost:
    total: 5042.811628671945
    torque: 4887.615185400817
    posture: 155.1964432711286
  solve_time_s: 3.448573456000304
  iterations: 12
  sha256:
    gait_p1_00_vy_p0_10_h_p0_10.yaml: ab9bf0d90d320180a97612089b8018eed545f26d2d2cafeffba1f3f51f889dbe
    gait_p1_00_vy_p0_10_h_p0_10.npz: 2dc6be7091c5a6877fa066cf75c7f815b64d0052dddaf884e44900cdcf373140
    gait_p1_00_vy_p0_10_h_p0_10_fit.npz: 507a700890d9febd6cc725ef1b2089697cda371f31beca787c3f2eb5b19785de
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -1.0
  problem_key: 61d491744792fcdf
  stem: gait_m1_00_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4562.965235710468
    torque: 4398.321464665451
    posture: 164.64377104501781
  solve_time_s: 3.6344437989973812
  iterations: 14
  sha256:
    gait_m1_00_vy_p0_20_h_m0_10.yaml: c75792e334f40a8c7006fc341f4514f3db8623fd97bbba7a6b674f4923b5b4c6
    gait_m1_00_vy_p0_20_h_m0_10.npz: 668e0f2400f254a93b32a31d14168edc8854eff5c6294d98269d134281306001
    gait_m1_00_vy_p0_20_h_m0_10_fit.npz: 9ec4e33222de56d3defdf495f61e5f27317ac83a05842165c16ca45eeb11a5f3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -0.8
  problem_key: f40a6f41e9b93f11
  stem: gait_m0_80_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4426.4141004597695
    torque: 4265.270565208675
    posture: 161.1435352510943
  solve_time_s: 11.49653848199523
  iterations: 15
  sha256:
    gait_m0_80_vy_p0_20_h_m0_10.yaml: a2cb8d1aeb555d060472eeb10a85aa8dab03479d8e98d3e0385b76277ba07b04
    gait_m0_80_vy_p0_20_h_m0_10.npz: b6f24f3d13a695929ff559479e89e93040759ed4aa37037b5aabd4268c071149
    gait_m0_80_vy_p0_20_h_m0_10_fit.npz: b1bfdd6b27021a3b42c455ee958c38799f253e16eed4552fbace6898789488c6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -0.6
  problem_key: b1342777a22fe12b
  stem: gait_m0_60_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4338.847608206469
    torque: 4182.684630575479
    posture: 156.16297763099016
  solve_time_s: 4.664360972994473
  iterations: 15
  sha256:
    gait_m0_60_vy_p0_20_h_m0_10.yaml: 29581a7f48fa146e4569c6ce560112911bd37c9c9e1feef84d61551349acd2f3
    gait_m0_60_vy_p0_20_h_m0_10.npz: b22e3e5520f71f30f2fbd1485bcf35b3b6758454934ef7beba6a595ea23f8a10
    gait_m0_60_vy_p0_20_h_m0_10_fit.npz: e05016dd4dcde4b588ec054e732909c4ce78a36202095b8628b37c8afeef8541
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -0.4
  problem_key: bf94a4d015687244
  stem: gait_m0_40_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4320.168878344766
    torque: 4216.507513973875
    posture: 103.66136437089062
  solve_time_s: 5.045859021003707
  iterations: 14
  sha256:
    gait_m0_40_vy_p0_20_h_m0_10.yaml: ca013a9e8d6dc3648a4593123a68d7568325ecebd2756d5a091d689767a5977f
    gait_m0_40_vy_p0_20_h_m0_10.npz: 6793fa1af9488a1a1b51e3b766d5cf79af6c97d9e38b03c140edcaf1b60246c6
    gait_m0_40_vy_p0_20_h_m0_10_fit.npz: 91d7d4c25654ac2519e1eb7440e10e9eddf664603bec362e49d25f338f6b32af
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -0.2
  problem_key: 0664fd046412de5e
  stem: gait_m0_20_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4394.72248443227
    torque: 4309.893315881862
    posture: 84.82916855040881
  solve_time_s: 4.8892002049979055
  iterations: 10
  sha256:
    gait_m0_20_vy_p0_20_h_m0_10.yaml: 077749a07fb3c199d672a712098b20fe94dc40fb5236da5e37f5bc35fc3721eb
    gait_m0_20_vy_p0_20_h_m0_10.npz: d14cbc4e6662174316bcc0a2f5a822cba2b8edd5488360fc63babe8b27a6bbad
    gait_m0_20_vy_p0_20_h_m0_10_fit.npz: 37ff28c7586cd08f54b638c2f3fc0255643d6b253666788d9e29099308e41e71
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.0
  problem_key: 5b06b3d94bb7050c
  stem: gait_p0_00_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4440.374484363179
    torque: 4354.982148454216
    posture: 85.39233590896347
  solve_time_s: 4.4064978919996065
  iterations: 10
  sha256:
    gait_p0_00_vy_p0_20_h_m0_10.yaml: f589426f38d494b3dd06a87d97ced59e828620fc1d4da162c8a44cc8aa6db367
    gait_p0_00_vy_p0_20_h_m0_10.npz: ee19907a827bcf8a6dde65a13ea47e053e8f47c43af5ee249ddb74e396947312
    gait_p0_00_vy_p0_20_h_m0_10_fit.npz: 00d86f7fa0da7911789065e62a3df016667a6b9fc4bbefada7e7c9b652709ad4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.2
  problem_key: fee9b8671d60ea8f
  stem: gait_p0_20_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4449.388626630563
    torque: 4363.977940686424
    posture: 85.41068594413869
  solve_time_s: 2.840308451995952
  iterations: 11
  sha256:
    gait_p0_20_vy_p0_20_h_m0_10.yaml: 2bb0079d5fc95c2c058667b6b6fe1a3cdeb9cdda6fd2b009725ea68f8cdd3a79
    gait_p0_20_vy_p0_20_h_m0_10.npz: 4ee5908d5d064f4cdcedfe6a1dca56bd0228f4883ea924524aaad47479c02184
    gait_p0_20_vy_p0_20_h_m0_10_fit.npz: b85800869b52a66d0929753580f9fe44e4c45d6354e543b57cc4b27f81203b62
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 53f2b4a52f2870ab
  stem: gait_p0_40_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4429.669875481975
    torque: 4325.6004543617455
    posture: 104.06942112023034
  solve_time_s: 3.6728003099997295
  iterations: 15
  sha256:
    gait_p0_40_vy_p0_20_h_m0_10.yaml: b86c03044d0d5a53fc137d947b60acb88789519b1347e30e5216141afacfe090
    gait_p0_40_vy_p0_20_h_m0_10.npz: f94f77865ad0b32ba3ba885b89ae0b076486c60e6f92aaff36b7806afb3f4ba4
    gait_p0_40_vy_p0_20_h_m0_10_fit.npz: f9a08dbaa7123d31e5795d5df977331105c1950a583fc4844fc069205d564f5d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.6
  problem_key: f88650ff279b0d78
  stem: gait_p0_60_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4500.544954314715
    torque: 4347.315996611191
    posture: 153.22895770352423
  solve_time_s: 5.4847194440008025
  iterations: 17
  sha256:
    gait_p0_60_vy_p0_20_h_m0_10.yaml: 361cbac1133c80276ee2d836d7d47e47b1c2912064e26a975e52043e781eaf68
    gait_p0_60_vy_p0_20_h_m0_10.npz: 0e91416128f6655917c3819aa936dcfe7f371c6d3599355c09f82d66e5108ca6
    gait_p0_60_vy_p0_20_h_m0_10_fit.npz: 119e628168a9714e9a65250afc4a02f0f92621be9e949d8654d03b75332eeb97
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.8
  problem_key: e95f2607a02cf0bc
  stem: gait_p0_80_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4635.764757398472
    torque: 4479.227800105782
    posture: 156.53695729269018
  solve_time_s: 4.47176238099928
  iterations: 14
  sha256:
    gait_p0_80_vy_p0_20_h_m0_10.yaml: 1cc92674f22ebb650330c5b5a184b3ac9e3699d34bebee5b22ccab1816ccb9e5
    gait_p0_80_vy_p0_20_h_m0_10.npz: f7307e5d7781a5742a0aef9f7eb2bec3f63f0bb67ea22d6be2dba0253dd53c2e
    gait_p0_80_vy_p0_20_h_m0_10_fit.npz: ea2cf7262525929e728e5cd86b469ac540d49410752c7640d76d801ce87edff0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 1.0
  problem_key: e6d08065c952000b
  stem: gait_p1_00_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4801.770625699248
    torque: 4643.332522979138
    posture: 158.43810272010904
  solve_time_s: 3.1100280600003316
  iterations: 13
  sha256:
    gait_p1_00_vy_p0_20_h_m0_10.yaml: 78f7c5975660a9bfb652151eb7080a45d7c2abf57c93dde61d07963786fe1f37
    gait_p1_00_vy_p0_20_h_m0_10.npz: 4e53b18e2f2e9e40d03c671dd879a19648efb275fa58ad005c671e0e43681aeb
    gait_p1_00_vy_p0_20_h_m0_10_fit.npz: 699a76abedbda74a74b7c1172342e5f531053aca54ce0f6bd65465792303693c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -1.0
  problem_key: 94a67726a6616043
  stem: gait_m1_00_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4300.184403301395
    torque: 4144.016953039843
    posture: 156.16745026155158
  solve_time_s: 3.591377756005386
  iterations: 14
  sha256:
    gait_m1_00_vy_p0_20_h_m0_05.yaml: 3bdd41b27df9855bd9cc9b6a044304251a55361139e9535e8cc9fdaf1a5c1003
    gait_m1_00_vy_p0_20_h_m0_05.npz: 5ce583ad0c1d18bb84f29893c8fc416b2ba16dd697e86e988c9be50631bb0613
    gait_m1_00_vy_p0_20_h_m0_05_fit.npz: 084e3859dfe1c5aa70ca7f25ecb021553f999d236a0778a24ea70bd45e46abc4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -0.8
  problem_key: 0905f66c6c71efac
  stem: gait_m0_80_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4158.590811080021
    torque: 4005.433755912535
    posture: 153.1570551674862
  solve_time_s: 8.812854048999725
  iterations: 16
  sha256:
    gait_m0_80_vy_p0_20_h_m0_05.yaml: 0398c60c457ae1d1f730a9788331eb69d61315b39e45cafb4cf106c77a79d272
    gait_m0_80_vy_p0_20_h_m0_05.npz: 4ab7404a512acbd2c617706d0f829853ab053e0fba5e53e35d0d68fdf0c9818b
    gait_m0_80_vy_p0_20_h_m0_05_fit.npz: 055bdeaf0a7f3413ad633a0b4c6102bc2f07c12db875021f659a5d8d1abeb497
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -0.6
  problem_key: 1a7e3fbd36026381
  stem: gait_m0_60_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4064.7603274502826
    torque: 3915.896506797989
    posture: 148.8638206522936
  solve_time_s: 5.919882633002999
  iterations: 15
  sha256:
    gait_m0_60_vy_p0_20_h_m0_05.yaml: 19e18bd63f6f9a175674ffede3909a027008d2eea69ac505532e5b91dbb03cc2
    gait_m0_60_vy_p0_20_h_m0_05.npz: 212faebdc23705610f82dbc4fa7a24c0ca3b6cd9a7e84d18fa3f29565eeb1ef0
    gait_m0_60_vy_p0_20_h_m0_05_fit.npz: 692e695a777e64d42a14b1f21b13726663cfae7108a4c8cc14ce2f85bcd3544c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -0.4
  problem_key: 5a1b8cead2a38f48
  stem: gait_m0_40_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4040.7732152610943
    torque: 3942.4080854982963
    posture: 98.36512976279815
  solve_time_s: 9.278471719000663
  iterations: 16
  sha256:
    gait_m0_40_vy_p0_20_h_m0_05.yaml: f091e31f27a5ea512efdaa20725e0d312b06897cfbbab8015c4d0e4f82263477
    gait_m0_40_vy_p0_20_h_m0_05.npz: 47bcfde57ead6af5370d4eca8fb2a265b93675bb0cb355da6a9e04e5dbcaa149
    gait_m0_40_vy_p0_20_h_m0_05_fit.npz: 79a5a269e6db30c5fd12f8e33b4324ecf9353b80e9da2b66013b566e153bc4f3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -0.2
  problem_key: 6b633cc0bf6b482b
  stem: gait_m0_20_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4108.860473735144
    torque: 4028.427243251456
    posture: 80.43323048368867
  solve_time_s: 4.605732151001575
  iterations: 10
  sha256:
    gait_m0_20_vy_p0_20_h_m0_05.yaml: c6532882db64c2fb799c8582054314ef5f5b1bcafc0fc819d8c55e24321886ed
    gait_m0_20_vy_p0_20_h_m0_05.npz: 14e0b323050870f351f40b3a909016e4baf44929321dfe4b4a0350e15a056414
    gait_m0_20_vy_p0_20_h_m0_05_fit.npz: 61846505b393f172067061d8b173583bb3ecfade153f05efdb302ba08abacf8c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.0
  problem_key: 369c00f703e1e7de
  stem: gait_p0_00_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4149.220381587482
    torque: 4067.8177420480692
    posture: 81.40263953941269
  solve_time_s: 4.447279580999748
  iterations: 10
  sha256:
    gait_p0_00_vy_p0_20_h_m0_05.yaml: ef268a25667936336b51cb65f186d16dc106315798212874ece89b6c2fe2b142
    gait_p0_00_vy_p0_20_h_m0_05.npz: 209a659306b862c59aa65bfcb33c3bae7027ce0372b600aedaec3b26695c5640
    gait_p0_00_vy_p0_20_h_m0_05_fit.npz: 7e1abbb34c6f9b0052a039b45359b794b81b3191cdba1a7dc469bcf95210f469
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.2
  problem_key: 83126f990b6d225b
  stem: gait_p0_20_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4154.4244596631615
    torque: 4072.3732257019774
    posture: 82.05123396118435
  solve_time_s: 2.7225078389965347
  iterations: 10
  sha256:
    gait_p0_20_vy_p0_20_h_m0_05.yaml: 3e7cca9dcad170be41488c21e71be9869e68193ebebb2a125af971582c779aef
    gait_p0_20_vy_p0_20_h_m0_05.npz: 308a92f76e11fc852aa9618e2ee8478397f06bd7e415ebb28192e799684bbeed
    gait_p0_20_vy_p0_20_h_m0_05_fit.npz: 88f2e9923068b23a1f015584edfc0d41bd16a59400ad043e72111ae6ec1b5f13
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 83898bfa7f018b11
  stem: gait_p0_40_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4131.539632611822
    torque: 4030.4129300974373
    posture: 101.12670251438378
  solve_time_s: 6.446504851002828
  iterations: 16
  sha256:
    gait_p0_40_vy_p0_20_h_m0_05.yaml: 506e3a3a18e6b008dccf5288ffc23afe298b7aee78741271284262daedcfd494
    gait_p0_40_vy_p0_20_h_m0_05.npz: fd12afa2f835d672c5608ccc3355a4165d9fa9e10aa07158ee7c04891c2cc4d8
    gait_p0_40_vy_p0_20_h_m0_05_fit.npz: 6894e698ed88595ea28ef7bb4d25f7cc5b19a0eb614dc26095196c6c31df0c27
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.6
  problem_key: 4308ea9bae844cdf
  stem: gait_p0_60_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4198.632330033764
    torque: 4048.09673960341
    posture: 150.53559043035466
  solve_time_s: 3.6020464960020036
  iterations: 15
  sha256:
    gait_p0_60_vy_p0_20_h_m0_05.yaml: 94c1f0040ab37e7238abcd06c8608c573493973f6de7848fa715d55a88e8f834
    gait_p0_60_vy_p0_20_h_m0_05.npz: 9538336387a1780cda75ca0f7502d601e4958ab72b640ffdec12ade92d4b16be
    gait_p0_60_vy_p0_20_h_m0_05_fit.npz: 3f2b7697a75d48ce684ece4f3fb8f62d49f48cd9185fe944620e7b1bacf97097
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.8
  problem_key: f6d97549d2e2aac3
  stem: gait_p0_80_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4331.727895728211
    torque: 4177.2385852215075
    posture: 154.48931050670356
  solve_time_s: 3.939461351998034
  iterations: 15
  sha256:
    gait_p0_80_vy_p0_20_h_m0_05.yaml: 8d7819303fa23e8887267f0710529731b56373e6fe5f923f64af5ee056e82c24
    gait_p0_80_vy_p0_20_h_m0_05.npz: 7fec4b5312cba92550a6dca6cfa0255961a9b5a6f46dcdcb02352a094986c4e0
    gait_p0_80_vy_p0_20_h_m0_05_fit.npz: 9d3a402392924cff8aa845fcedee039863eaeea27e27d87f1bbcd0638321e9a5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 1.0
  problem_key: 1a96c6ef312e7eb2
  stem: gait_p1_00_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4496.836020353489
    torque: 4339.93363302356
    posture: 156.9023873299298
  solve_time_s: 3.2714525039991713
  iterations: 12
  sha256:
    gait_p1_00_vy_p0_20_h_m0_05.yaml: 3215513e8923043cdb327fbe1dbe3facf3978ac41f0c49bf9aec670df3c13892
    gait_p1_00_vy_p0_20_h_m0_05.npz: f48b2577ad3b6b3da0758db47823a6fac45134c2d0c8a09f2bddcbf42abe81e0
    gait_p1_00_vy_p0_20_h_m0_05_fit.npz: 3b2a4523fbfacc89ddd7617795b78a545d8a000c631a57bfa5528c3b673ae15f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -1.0
  problem_key: bf1b69bf17531735
  stem: gait_m1_00_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.10 m/s
  cost:
    total: 4066.213204340654
    torque: 3917.3945959760713
    posture: 148.81860836458287
  solve_time_s: 4.020588822000718
  iterations: 15
  sha256:
    gait_m1_00_vy_p0_20.yaml: 67cea0f5816003a541245c76124eb36c5270a65b3f3d5b86d3b33141720ba6f5
    gait_m1_00_vy_p0_20.npz: b228115c75dbec101435612c923d47d6269c3545bfe3908c817e404422d6781e
    gait_m1_00_vy_p0_20_fit.npz: 77e491b7d6fa4de7e3b3e68b0781608f1f8489a0a419da9e5e4c29b61d60e36c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -0.8
  problem_key: 7db3dfd737a36b1d
  stem: gait_m0_80_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.10 m/s
  cost:
    total: 3907.1966823155476
    torque: 3759.163174368856
    posture: 148.03350794669166
  solve_time_s: 7.70424529400043
  iterations: 15
  sha256:
    gait_m0_80_vy_p0_20.yaml: a9194deb6be3373a3e4f1f3810eec9e5f699aa3669b51fdb50bcd97627e6a88d
    gait_m0_80_vy_p0_20.npz: 312feccbc87e0e5b714fef3653c1a310407f615cdbbe002b8efefeb2d0bf6064
    gait_m0_80_vy_p0_20_fit.npz: 5d556dea40a144653c79b9acd7f45c64767ba1849b6646f09357c962cf3e7e83
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -0.6
  problem_key: 18cfe3c75889ae6f
  stem: gait_m0_60_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.10 m/s
  cost:
    total: 3794.350210683171
    torque: 3650.0193076144506
    posture: 144.33090306872057
  solve_time_s: 5.780861008999636
  iterations: 16
  sha256:
    gait_m0_60_vy_p0_20.yaml: a2500ab582610ed3473b463d1293392e69c5dbcf010e1114db470ac63b602827
    gait_m0_60_vy_p0_20.npz: 43b36186eacdfa8aece2f057f269b831e127d6b51e7efc61444a4675441448fc
    gait_m0_60_vy_p0_20_fit.npz: 077ad7baf9feb939c9ac50e960ac0954eb4b6a02c243ba1c75f6037cf6ef9b8b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -0.5
  problem_key: 164dec9551d8b1c4
  stem: gait_m0_50_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.20 m/s
  cost:
    total: 3755.9396161194727
    torque: 3618.525172185781
    posture: 137.41444393369162
  solve_time_s: 5.396416855997813
  iterations: 24
  sha256:
    gait_m0_50_vy_p0_20.yaml: 341bfd188cd9bc1ab57cfc02b404d156d4568296c17883ccc28b4deb95d446d3
    gait_m0_50_vy_p0_20.npz: a0d2e6f04e4f2f914d03a2b4b12a5fe4c0c1aeb3ecac83eb73421bd9ef18a29f
    gait_m0_50_vy_p0_20_fit.npz: 33b112b0f1c03dbbff843aa8990c4d89ed50c19d952697f54a0b7a0f539b5b11
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:1183
- speed_mps: -0.4
  problem_key: d5f9ce39c70ecdc6
  stem: gait_m0_40_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.10 m/s
  cost:
    total: 3758.891461318213
    torque: 3666.991764124753
    posture: 91.89969719346017
  solve_time_s: 7.575698935994296
  iterations: 15
  sha256:
    gait_m0_40_vy_p0_20.yaml: f8a02cdb5e2764d92b4e76eadde86553f79bda6ad1389f4309f638aafdace5e1
    gait_m0_40_vy_p0_20.npz: 0d5c97790ea3f6bf3a19645fcf3a8a67c2598fbba8f2e2bed1b0c73743526312
    gait_m0_40_vy_p0_20_fit.npz: 6b401c3f8d3b9e3f38da16c6528b2b2431edf1d01f3f4f836736d357d03c5810
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -0.2
  problem_key: ea9555e9a050aa4e
  stem: gait_m0_20_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.10 m/s
  cost:
    total: 3820.1141186487657
    torque: 3748.001696804655
    posture: 72.11242184411103
  solve_time_s: 8.72470564100513
  iterations: 16
  sha256:
    gait_m0_20_vy_p0_20.yaml: 9881d64eb7adde05d8d629b3e0d9a771b7e452a74e9b46f830970b7adb77a55b
    gait_m0_20_vy_p0_20.npz: 5c294e5275dbb3372d48a138dd3ccab46a500aeceeb492ee9e39ba53d5faa9bc
    gait_m0_20_vy_p0_20_fit.npz: ee052a60d88e2fe1170be139b1dee0d36cb9195f533f3055dc44f864eb986391
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.0
  problem_key: 5db4cab1ede3df93
  stem: gait_p0_00_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.10 m/s
  cost:
    total: 3854.53877571083
    torque: 3782.3034680593255
    posture: 72.23530765150426
  solve_time_s: 4.942212804999144
  iterations: 14
  sha256:
    gait_p0_00_vy_p0_20.yaml: 7ba01746e754f75ce90c6acdf9f6fd0cfb601b74a94d3a54cb9856ed8160fad7
    gait_p0_00_vy_p0_20.npz: 16f7860effe7bff41f73156f5810f4a970d8a86a596db0b778265a0e7bb391be
    gait_p0_00_vy_p0_20_fit.npz: b38872942818177407908e89e675de7c34772c7e96496425b9b928c8c1c22ce8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.2
  problem_key: a0dfbb21e3f53351
  stem: gait_p0_20_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.10 m/s
  cost:
    total: 3851.5206837725227
    torque: 3778.7175369435763
    posture: 72.8031468289465
  solve_time_s: 3.4436176309973234
  iterations: 15
  sha256:
    gait_p0_20_vy_p0_20.yaml: edac3c49ea24bcb5545ee499ab7d6fe8ab6c0202e498e30e5ce8e4c4ca5e4a27
    gait_p0_20_vy_p0_20.npz: 1be4d50e7344fdb15e3632d76d74016299639eacef6bd85cf5fed1a9f2e1d632
    gait_p0_20_vy_p0_20_fit.npz: 85eb486f3430bd8796adba49bf2f907d57e657fc1acfee6ce8996d6e13e4d687
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.4
  problem_key: f332c644b46febce
  stem: gait_p0_40_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.10 m/s
  cost:
    total: 3820.2597245654088
    torque: 3728.7562694462044
    posture: 91.50345511920412
  solve_time_s: 6.102816149003047
  iterations: 18
  sha256:
    gait_p0_40_vy_p0_20.yaml: c24c4f69e2021a08af26813fe43699eed6433a42ead079d893874d9ebb984934
    gait_p0_40_vy_p0_20.npz: 67ba836aabd97a5c0c4e52a40ba9964a34bb57d8f6421229144100727c5ce408
    gait_p0_40_vy_p0_20_fit.npz: ca95e83fab21e9d97b752df14fb29872650e2d8a1373cb6d2c704e58c1830311
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.5
  problem_key: 8ab1987e6ccbb602
  stem: gait_p0_50_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.20 m/s
  cost:
    total: 3832.41067286434
    torque: 3695.3291574563746
    posture: 137.0815154079657
  solve_time_s: 5.533029322999937
  iterations: 25
  sha256:
    gait_p0_50_vy_p0_20.yaml: 7f04b53e8871b61eb0c2504a52dd96a98d1fca7be6c9fd79b91926e0b0867f03
    gait_p0_50_vy_p0_20.npz: 88602fe5db40b8bc86b8177bb34733091b37a2499805bbc734b25065fc32baf3
    gait_p0_50_vy_p0_20_fit.npz: dc579ab204c0cb807b3655b4d845c937dab5a92f30462c9d2458bb7919e5e010
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:1183
- speed_mps: 0.6
  problem_key: 4477da3e77a6e1a1
  stem: gait_p0_60_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.10 m/s
  cost:
    total: 3886.6234109813095
    torque: 3742.7427427104503
    posture: 143.8806682708588
  solve_time_s: 3.832867767996504
  iterations: 16
  sha256:
    gait_p0_60_vy_p0_20.yaml: 60e3bd938cb0161a1ea611d54ec1186a32dd37a927fcead8d3e401334fe1059a
    gait_p0_60_vy_p0_20.npz: 0b3bafef81c6a7c8d6d9c4513f0389dd89924d35f7716140ab60e5e6015749fb
    gait_p0_60_vy_p0_20_fit.npz: 9b67f7c9a81e929c508681f772c7ea3606a948a996fb65d5da0cf54ed3201a62
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.8
  problem_key: 177016e213d0e722
  stem: gait_p0_80_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.10 m/s
  cost:
    total: 4032.8200126644797
    torque: 3883.537352281948
    posture: 149.28266038253162
  solve_time_s: 3.374874870001804
  iterations: 14
  sha256:
    gait_p0_80_vy_p0_20.yaml: c3403b489215586a793a3b30d131f429f116fda6bdac8457e8cf0a52d3ae071e
    gait_p0_80_vy_p0_20.npz: 523e3ae4405705902279891644b2ad62c3df191bbead6ce1e6d2684209954b04
    gait_p0_80_vy_p0_20_fit.npz: 6bb703daa576c669141fbe603fff8505842549c1495b72e4313ac2f991d76a4e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 1.0
  problem_key: a4c59fcb31b43e72
  stem: gait_p1_00_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.10 m/s
  cost:
    total: 4219.699624080813
    torque: 4065.6626283999744
    posture: 154.03699568083817
  solve_time_s: 4.296409563998168
  iterations: 13
  sha256:
    gait_p1_00_vy_p0_20.yaml: 8d0bc78d95912e61c18e2ee9417f2704591f9fbcb6a19cd07dcc57fde8aade53
    gait_p1_00_vy_p0_20.npz: b9aca6ed30d0f5359b51896812f033a071e8b85bdf71ebbd8103a141038634c9
    gait_p1_00_vy_p0_20_fit.npz: 708739262096623c9daaefe94ad6b88d27c8994a9ea5f38f70fbc60f78469f82
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -1.0
  problem_key: b76396f19c60167a
  stem: gait_m1_00_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4505.257201061445
    torque: 4356.344727621214
    posture: 148.91247344023117
  solve_time_s: 3.5207463719998486
  iterations: 14
  sha256:
    gait_m1_00_vy_p0_20_h_p0_05.yaml: 77bbb82a7a1cb43342b7688ebd3b873177929c95533df0b0642e17198963c856
    gait_m1_00_vy_p0_20_h_p0_05.npz: d27a8b7531bd5ac80f65309e23240f2af49e7ee78748c8690f54b853c0ba6525
    gait_m1_00_vy_p0_20_h_p0_05_fit.npz: 0d81c6263603bec4513a73e912b1ef02ae05ceaf055c6ab93c802ddf29cdb560
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.8
  problem_key: 247814124ddf1e26
  stem: gait_m0_80_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4351.785529699262
    torque: 4203.315927547186
    posture: 148.46960215207525
  solve_time_s: 11.324791286999243
  iterations: 14
  sha256:
    gait_m0_80_vy_p0_20_h_p0_05.yaml: 4117b4996d196f174977ff1d48798995695fcef4fa8257bee804c0c4f242bea0
    gait_m0_80_vy_p0_20_h_p0_05.npz: 09796353b38947065cdc0e9ddc88ee11529342dc7443f45fb8c7d6d0219f70ad
    gait_m0_80_vy_p0_20_h_p0_05_fit.npz: 238d9034bee5c2824846cacd912eae0c527aaf8e5b58a5b6a7861df6525ad51a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.6
  problem_key: 7c83c107b121d74a
  stem: gait_m0_60_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4242.555700129624
    torque: 4097.085987800868
    posture: 145.4697123287567
  solve_time_s: 6.241136409000319
  iterations: 15
  sha256:
    gait_m0_60_vy_p0_20_h_p0_05.yaml: 29f616631fc14e242bcbaf246824e5987729514cdd28acae8012f7535a23a02a
    gait_m0_60_vy_p0_20_h_p0_05.npz: cdebb59338645f42e7c4fd9824d6ecec4a7ec665add0bd35d00c1343a1a122af
    gait_m0_60_vy_p0_20_h_p0_05_fit.npz: ae1047c8058f1a41429594c2c39d8f0ac59b8a12ada1199633ded137e0adc95c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.4
  problem_key: 83fd5f21724f27cd
  stem: gait_m0_40_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4199.444840691857
    torque: 4099.882183571408
    posture: 99.56265712044956
  solve_time_s: 6.573654991007061
  iterations: 16
  sha256:
    gait_m0_40_vy_p0_20_h_p0_05.yaml: beac218a015772b9b56a0201a9f3ac928a06aba2203271c3e4c97eff54c6e9e1
    gait_m0_40_vy_p0_20_h_p0_05.npz: 05e0c933c91d0528c7999eeea3eceaa4e1fee4ca035cd7cbf2b6c91fd58497c6
    gait_m0_40_vy_p0_20_h_p0_05_fit.npz: 2d0191c506df2ac811a26a88b8d0db1f4a9e9c4940750f9c064b09b595798621
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.2
  problem_key: 723874569af2c803
  stem: gait_m0_20_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4250.32514656581
    torque: 4169.445170063705
    posture: 80.87997650210579
  solve_time_s: 5.062954964996607
  iterations: 11
  sha256:
    gait_m0_20_vy_p0_20_h_p0_05.yaml: 84c453d4fcc708e8425465de648f3c328cddcb6118b430a5dc4a5812dcf0982c
    gait_m0_20_vy_p0_20_h_p0_05.npz: 8ccbc7257b58d42ef799dab90e60c7c5ed535e5cf4dede80a67e24a095cdf6f2
    gait_m0_20_vy_p0_20_h_p0_05_fit.npz: aa57934dfbc905b8da33e332b0a94a4f061e1e1c021954436e36615f629b113f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.0
  problem_key: a842a39e4f7787fd
  stem: gait_p0_00_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4279.8645237623905
    torque: 4198.850492690351
    posture: 81.01403107203973
  solve_time_s: 4.269497297995258
  iterations: 9
  sha256:
    gait_p0_00_vy_p0_20_h_p0_05.yaml: d68cab35fdf4e93f9590a3210d929a547dc4acbffc5bbba31f2fa0734be26c9a
    gait_p0_00_vy_p0_20_h_p0_05.npz: c6f1dc6107bb84a0b1c53e8ddafee89ff382f20fa1fb9ff463c0ea06e100746b
    gait_p0_00_vy_p0_20_h_p0_05_fit.npz: 8043377ba6142456a5327c8e42f5891b08b9ddacb8b6b6ae053b05b23bff6637
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.2
  problem_key: 10b3504a10234e1a
  stem: gait_p0_20_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4278.991570368929
    torque: 4197.5576381438295
    posture: 81.43393222510079
  solve_time_s: 2.7249822599987965
  iterations: 11
  sha256:
    gait_p0_20_vy_p0_20_h_p0_05.yaml: 5dc3a0db40e7479986a20c503e5953a4729634e422ab7231cf48908b5f5f50bf
    gait_p0_20_vy_p0_20_h_p0_05.npz: bc8fd8066396329e12e360a4efe1f5b39ef4a7b847cd3403e84d6c2b4df65e9e
    gait_p0_20_vy_p0_20_h_p0_05_fit.npz: 446cb15a4cb31961be490711a4dbf72eb7f1b473c7194809336c439bcea10d06
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 2442a4f52943a941
  stem: gait_p0_40_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4256.019054691608
    torque: 4154.834283953196
    posture: 101.1847707384118
  solve_time_s: 5.2178299439983675
  iterations: 15
  sha256:
    gait_p0_40_vy_p0_20_h_p0_05.yaml: 4fb0347ff5906752b2705012cd01c64d5dbad7340afab0771a93b8cd028c2d12
    gait_p0_40_vy_p0_20_h_p0_05.npz: bd58fdc59915047f030b8a0c7156eb9427a095126606487394c73a831a78225c
    gait_p0_40_vy_p0_20_h_p0_05_fit.npz: 4a30dff501522dc64e0a2aea6aeb28dc3289bb4468c08c6b6bf32e0efd3a19c4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.6
  problem_key: 3ece086e30284289
  stem: gait_p0_60_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4327.917219953614
    torque: 4177.113074298059
    posture: 150.8041456555548
  solve_time_s: 6.886144738004077
  iterations: 17
  sha256:
    gait_p0_60_vy_p0_20_h_p0_05.yaml: 41acb193b297596b00d836e20e155f6aec1049cadf7f2d754ee65acf2dd67d57
    gait_p0_60_vy_p0_20_h_p0_05.npz: 4e255ba28983919c01108c23c9623f5cb59bbf119e1e4a1a0e6952ef6c7c5f2f
    gait_p0_60_vy_p0_20_h_p0_05_fit.npz: ea323875d320e641dc81de665dc833d08e2f75f93423777d27a65576ada32da2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.8
  problem_key: f149c288d287cc58
  stem: gait_p0_80_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4468.119711468533
    torque: 4311.064511096015
    posture: 157.05520037251836
  solve_time_s: 3.5124912790051894
  iterations: 14
  sha256:
    gait_p0_80_vy_p0_20_h_p0_05.yaml: 6adcc6fe34c62ef1a2a8f691a9a946c15079bcca66f8f090174cf9ef0b332244
    gait_p0_80_vy_p0_20_h_p0_05.npz: 46f79615cdbc25f55b2eb17f1a659800dcefb4d6b872cff7836b158923392139
    gait_p0_80_vy_p0_20_h_p0_05_fit.npz: abf02114fdf2b09c066aaf7eef6699038a99fa2104e5d53bea5ef386b5af5a75
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 1.0
  problem_key: e9d22289d545ba20
  stem: gait_p1_00_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4648.658129450312
    torque: 4486.207472987799
    posture: 162.45065646251373
  solve_time_s: 4.705130027999985
  iterations: 15
  sha256:
    gait_p1_00_vy_p0_20_h_p0_05.yaml: 6a08c18c0981845e657608397ce041a889b54e46ffbdb0d89d6febf02a62f3a7
    gait_p1_00_vy_p0_20_h_p0_05.npz: 43026cec9b0d6d1b1149934db8a494e875b7cdd89f05a2c58067e16c09132291
    gait_p1_00_vy_p0_20_h_p0_05_fit.npz: 565c00a16fbcf22cbe09147ec27ab44ebf688f5caa929f926a9e99a201a63572
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -1.0
  problem_key: 61feed62e34ab25d
  stem: gait_m1_00_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4924.76549507627
    torque: 4775.679643312021
    posture: 149.08585176424904
  solve_time_s: 6.625124584999867
  iterations: 13
  sha256:
    gait_m1_00_vy_p0_20_h_p0_10.yaml: 6abc08745c0a49c404ab971bb40677f9018d5aded6ae43386c0775a2c4edd1f6
    gait_m1_00_vy_p0_20_h_p0_10.npz: 4f8cc107c6a7abdc57fbc782475b8425bdd41d06142b10d3067153f19151f7e0
    gait_m1_00_vy_p0_20_h_p0_10_fit.npz: 18f559002e0f1cadf54b8abc4ce819fb653e1e28b4ffcdf1e4d9050534e3c872
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.8
  problem_key: d4932ceb0f17f941
  stem: gait_m0_80_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4775.125760373771
    torque: 4626.430596434055
    posture: 148.6951639397164
  solve_time_s: 6.634716886001115
  iterations: 14
  sha256:
    gait_m0_80_vy_p0_20_h_p0_10.yaml: 565de1d61bb1b39fd0d12ce889d6393036937a556f768f7d387a9db933d16485
    gait_m0_80_vy_p0_20_h_p0_10.npz: 864fa44e57231bb4e1686224a47c4f04029dc01277a3735007921a4ef2aa1f17
    gait_m0_80_vy_p0_20_h_p0_10_fit.npz: 3911b0bc69f5b998e8986613178e679d2594a26c6a61e05d466e206902befd12
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.6
  problem_key: 0d8e7bc5ee2091a9
  stem: gait_m0_60_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4668.952086674308
    torque: 4522.659110658373
    posture: 146.29297601593493
  solve_time_s: 8.69007566000073
  iterations: 15
  sha256:
    gait_m0_60_vy_p0_20_h_p0_10.yaml: 9b9415457eda2fd9984ab6965534095157f9cee622ff748fa81d9fdc4f7783ae
    gait_m0_60_vy_p0_20_h_p0_10.npz: 16eab42b1fcea74bc70a8537a6813303f6aa3318ec2c020b424e58e8d244bd76
    gait_m0_60_vy_p0_20_h_p0_10_fit.npz: 1ff8f5e872a11674bc1509ac34fa607c3512d45993e1406532046cbfcd5c40b4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.4
  problem_key: 38001fd864c52b00
  stem: gait_m0_40_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4624.301860283962
    torque: 4520.820859137153
    posture: 103.48100114680942
  solve_time_s: 6.598661552001431
  iterations: 15
  sha256:
    gait_m0_40_vy_p0_20_h_p0_10.yaml: b717e15dd4a4251bcc03fec20233e60c7bb068c5aef67676058b93acc6c81722
    gait_m0_40_vy_p0_20_h_p0_10.npz: 77bd0c5f7316de95e9b5468056abd22598fce34d9e28ce052ecf776126e250bd
    gait_m0_40_vy_p0_20_h_p0_10_fit.npz: 86c4081be131ef443c9219a2a3c19f1025dca8229ebf5c42a32e922a4ccfdd30
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.2
  problem_key: 00f8f96e900a0f53
  stem: gait_m0_20_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4674.01892944397
    torque: 4588.951814697517
    posture: 85.06711474645343
  solve_time_s: 5.200712448997365
  iterations: 10
  sha256:
    gait_m0_20_vy_p0_20_h_p0_10.yaml: 0240207df549cf1e5a277f0921ec55df84e3ea85e7e304fedd12e4b350c83dbb
    gait_m0_20_vy_p0_20_h_p0_10.npz: c973ff9b554db6ebccd6ab97f13e7a908ea280f493908f9dbd8eadd3c6995260
    gait_m0_20_vy_p0_20_h_p0_10_fit.npz: 81b8509d35fca4d3e40439d6a0db666cf0207b177c83d564738c0c027a99743b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.0
  problem_key: a574becd41232640
  stem: gait_p0_00_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4704.415259469217
    torque: 4618.769868192295
    posture: 85.64539127692241
  solve_time_s: 3.6947060960010276
  iterations: 10
  sha256:
    gait_p0_00_vy_p0_20_h_p0_10.yaml: c75ab8e1e020c2ce2cb565655b5645aa052f792d14dcaddf4da7f94a24db3363
    gait_p0_00_vy_p0_20_h_p0_10.npz: 2f5bcc592d93c30259bab287fb4c8da3f385a283238da640994127213264dec6
    gait_p0_00_vy_p0_20_h_p0_10_fit.npz: a680313215242a29b48a3e2196ab26014baf5bdbb8b08654f68666e1dd90fcb4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.2
  problem_key: de878469a7ca5fb9
  stem: gait_p0_20_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4704.260441368269
    torque: 4617.54907410007
    posture: 86.71136726819955
  solve_time_s: 2.379835642001126
  iterations: 10
  sha256:
    gait_p0_20_vy_p0_20_h_p0_10.yaml: 56531585ebec5567a5a15e09247b5aa58f37d8e16c0b06fb9c1a2e97dc6332d4
    gait_p0_20_vy_p0_20_h_p0_10.npz: 30e6c1ebd04fc9df223651c01c41dc282a70a7094ba66a65cf5b186a2ece8903
    gait_p0_20_vy_p0_20_h_p0_10_fit.npz: 14d0e6d185bd373200bf5c26de89147f8982bdd6e779cc5df83ebaf6148df0b1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 4c119a6417df4e13
  stem: gait_p0_40_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4683.448265748171
    torque: 4575.548068257573
    posture: 107.90019749059762
  solve_time_s: 4.059289217999321
  iterations: 16
  sha256:
    gait_p0_40_vy_p0_20_h_p0_10.yaml: 359e0f898b4c765a57b38c392ca89ac5d5a9b89ab3e86bce83bfa2a4c3ea3f31
    gait_p0_40_vy_p0_20_h_p0_10.npz: 871c37fb9859be0ae83775554057eb66e02ef7f3f4b200dd5d42bdd236aff2cd
    gait_p0_40_vy_p0_20_h_p0_10_fit.npz: 788465f97c4034629681f4b5b851e4c456e13ce87b1c1365fa154504c2ab5fbb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.6
  problem_key: ff41f95e3ddff4fd
  stem: gait_p0_60_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4758.123935690816
    torque: 4603.22461359469
    posture: 154.89932209612675
  solve_time_s: 5.3967405630028225
  iterations: 20
  sha256:
    gait_p0_60_vy_p0_20_h_p0_10.yaml: 95b9f0728d3510c6ce410d30a0dde3dec39393597d9fc8191b5a4aaa0caf6012
    gait_p0_60_vy_p0_20_h_p0_10.npz: 6c828c1fa44159e58b33faad5c73fabbab82539d0ce04f2c01cecf703da4e89f
    gait_p0_60_vy_p0_20_h_p0_10_fit.npz: b2dd981581190e95d6651d496ab38f30e6472999850aa1046d5137ddc1be240b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.8
  problem_key: 2809beec3762f167
  stem: gait_p0_80_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4896.032396006645
    torque: 4731.600912056728
    posture: 164.43148394991675
  solve_time_s: 8.430858859996079
  iterations: 31
  sha256:
    gait_p0_80_vy_p0_20_h_p0_10.yaml: fddcaf76e6bc0007b0af350025a7682f65071f4955d13ab843e93f822e288217
    gait_p0_80_vy_p0_20_h_p0_10.npz: 541ce6a048f293b6452ecfe3f6d761aebca165de13c1ab1810dadfe9b5500d54
    gait_p0_80_vy_p0_20_h_p0_10_fit.npz: 8d01523b47af99bbd575f7981482acbfa066b8cbc29a8023e4ba0d867a94b0d1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 1.0
  problem_key: 7824b6dfb17bbfb3
  stem: gait_p1_00_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 5074.086285852043
    torque: 4903.427165781419
    posture: 170.6591200706245
  solve_time_s: 3.8568031110044103
  iterations: 14
  sha256:
    gait_p1_00_vy_p0_20_h_p0_10.yaml: 78260eef307c22e7b9d54333901116e9aa0f30ec6752c64a770ed9cdd31d4df9
    gait_p1_00_vy_p0_20_h_p0_10.npz: a59e2c5e9333f1e8baa76f3e51095f4c0b6255a97368ae7d0084753b87aef3d1
    gait_p1_00_vy_p0_20_h_p0_10_fit.npz: 9ce4545eb566e9f0642ef9229f294f42be4cbab2cca241278659c9793e03d975
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -1.0
  problem_key: 39c3530eae06ef2a
  stem: gait_m1_00_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4612.376168296441
    torque: 4423.277708784593
    posture: 189.09845951184823
  solve_time_s: 4.221876422001515
  iterations: 15
  sha256:
    gait_m1_00_vy_p0_30_h_m0_10.yaml: fe6b83e024988490a2cfeeef337d15bcf2e7dd608e29b7597177491d498525a5
    gait_m1_00_vy_p0_30_h_m0_10.npz: f0b1211db5f4fd7c52e3e48d4f7f395d047b12ddc95c1361f37d13c1377484cb
    gait_m1_00_vy_p0_30_h_m0_10_fit.npz: ec1d8a5a1e06b427a627d39170b4f8701f31429053ef73e1a9bf2102c6fc4fdd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -0.8
  problem_key: c080beee4b8f26d9
  stem: gait_m0_80_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4477.448111200873
    torque: 4292.923529153544
    posture: 184.52458204732915
  solve_time_s: 14.090324924000015
  iterations: 22
  sha256:
    gait_m0_80_vy_p0_30_h_m0_10.yaml: 4ea01b5d7910059cdd9a100d0c4534a29aa91223b08f05f01db16788a1e5f381
    gait_m0_80_vy_p0_30_h_m0_10.npz: 3774997bbf191705bb4da3347962412ed7fa2e4ad75d0339484127419dd1d061
    gait_m0_80_vy_p0_30_h_m0_10_fit.npz: 5a54d6791ab3a61b7203b5a853e2072c29d52c3a60f186cd5e7bc4a003749438
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -0.6
  problem_key: 7be78c9246c3e17e
  stem: gait_m0_60_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4393.686034183588
    torque: 4218.122336373961
    posture: 175.5636978096266
  solve_time_s: 3.942103578003298
  iterations: 16
  sha256:
    gait_m0_60_vy_p0_30_h_m0_10.yaml: 91ab9a610b5b489d454179156529cc016e82915097c85632e24930d170f79566
    gait_m0_60_vy_p0_30_h_m0_10.npz: 875a924376fe78e5a858230faeb6aa34dba2ab0b050e024398670aa22a88afee
    gait_m0_60_vy_p0_30_h_m0_10_fit.npz: d5ebbe089599742b208357982ea24b8d7e08de38e344536e5313d4bd66693920
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -0.5
  problem_key: 5e6fb29d2228a294
  stem: gait_m0_50_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s, h -0.10 m
  cost:
    total: 4371.018306436854
    torque: 4206.834665689686
    posture: 164.18364074716894
  solve_time_s: 7.0039500200000475
  iterations: 29
  sha256:
    gait_m0_50_vy_p0_30_h_m0_10.yaml: c3c83c0eed60717827eeff9502526378a4f12b404d31e017bfdc67a226e45dc8
    gait_m0_50_vy_p0_30_h_m0_10.npz: 347a55d687abf9774de46849bab8f3a74d1ff7e304cb021e81ba1cfd1a7d2f1f
    gait_m0_50_vy_p0_30_h_m0_10_fit.npz: 1e0845fe867b65a59f3c444b90563f266e5de366005c99e7c104e38cd1df1f62
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:1306
- speed_mps: -0.4
  problem_key: c2435f6421ea5e79
  stem: gait_m0_40_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4422.936247771401
    torque: 4309.903254123907
    posture: 113.03299364749381
  solve_time_s: 15.674627185995632
  iterations: 22
  sha256:
    gait_m0_40_vy_p0_30_h_m0_10.yaml: e36468b3af07732f4e2292c67ef9e859c72a8cee1fba8773b7063cd6b4ad3bf9
    gait_m0_40_vy_p0_30_h_m0_10.npz: 7f455e8400c1e7a5d73152d85db97d3683bc778e0aee503f7a454eb7d7d0fda2
    gait_m0_40_vy_p0_30_h_m0_10_fit.npz: 7242a3d27c429262e3c95e28b63d9ee07992d417b008a63065268f64d894c73c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -0.2
  problem_key: 04a9d99fcf0e37c4
  stem: gait_m0_20_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4533.0997046215525
    torque: 4418.082444922822
    posture: 115.01725969873016
  solve_time_s: 4.503103873998043
  iterations: 10
  sha256:
    gait_m0_20_vy_p0_30_h_m0_10.yaml: ab4b593e4df63e9f5045c85f69c319dc68c7c0d1d9f8c442d5845c094bd8c4af
    gait_m0_20_vy_p0_30_h_m0_10.npz: a1c80f49cbf655e597092bb5331f3affce27a8b529bdda24d509f9777ed0075f
    gait_m0_20_vy_p0_30_h_m0_10_fit.npz: aac58eeb059c8f410fb9912b7fa671a5be278adf37b1c95aa255febfcd9994b2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.0
  problem_key: fccc9797d572923a
  stem: gait_p0_00_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4587.787080013924
    torque: 4466.679623389537
    posture: 121.10745662438742
  solve_time_s: 4.80906812199828
  iterations: 10
  sha256:
    gait_p0_00_vy_p0_30_h_m0_10.yaml: 8eb3feec643a0b8d73c7d67810af23faee4cf0c2b4236be5005be787188b0f0d
    gait_p0_00_vy_p0_30_h_m0_10.npz: e2539b2b039ceacbc90a0e10032c5f544cade130914aa13ac8ff9fc8101ceea9
    gait_p0_00_vy_p0_30_h_m0_10_fit.npz: df6c4f57c5f56670755555c618fef0fd08edec6f31ef42512618d45fa6ecfc88
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.2
  problem_key: 1de27e5325b57570
  stem: gait_p0_20_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4587.068119912007
    torque: 4471.78033141179
    posture: 115.28778850021683
  solve_time_s: 2.4563019099950907
  iterations: 10
  sha256:
    gait_p0_20_vy_p0_30_h_m0_10.yaml: a1b7480141003d0ee933a3b70ed56d6f4829a38fb2fdd2325740e98f85e31c5b
    gait_p0_20_vy_p0_30_h_m0_10.npz: c48aefcbe51c7393ea02b422c12e8a7f7764c22cedc9baf726c18d05c630df1d
    gait_p0_20_vy_p0_30_h_m0_10_fit.npz: 86ffc3b616755482e2cc86480a75c426b57b0585bdd504e5c2e2661e6c45f1fd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 2041c813a626d47a
  stem: gait_p0_40_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4530.911297546874
    torque: 4417.715999295197
    posture: 113.19529825167649
  solve_time_s: 5.52739684900007
  iterations: 20
  sha256:
    gait_p0_40_vy_p0_30_h_m0_10.yaml: 0814dded5db889da653a9ce005fc684b1864de2de460170f44f224333502b7b5
    gait_p0_40_vy_p0_30_h_m0_10.npz: 195a6290530fae8dd3d4d162a15bd28895272b36d22a772283c3fc8dc4a706cf
    gait_p0_40_vy_p0_30_h_m0_10_fit.npz: b65425354438b555abe72b7886f04e8427f0a020e9420202e22be234dd8a52d0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.5
  problem_key: a65501f616fb7de4
  stem: gait_p0_50_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s, h -0.10 m
  cost:
    total: 4502.031237552119
    torque: 4335.415884789139
    posture: 166.61535276297934
  solve_time_s: 6.171348415999091
  iterations: 27
  sha256:
    gait_p0_50_vy_p0_30_h_m0_10.yaml: 892510b507c8c716fca024160d028efa59c44432d7c15c246c4467e622e5bc59
    gait_p0_50_vy_p0_30_h_m0_10.npz: e4703d91a3ea27f8a1d36d7f033d4934f70f1983dddac208c56339fdc7695d0c
    gait_p0_50_vy_p0_30_h_m0_10_fit.npz: bfed94de579707306195f9f99cf66060073ea730ee23ab03284d7df572dbd665
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:1306
- speed_mps: 0.6
  problem_key: a8acc63b1c7d9483
  stem: gait_p0_60_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4551.575615038519
    torque: 4376.490023913553
    posture: 175.08559112496647
  solve_time_s: 4.214849051000783
  iterations: 16
  sha256:
    gait_p0_60_vy_p0_30_h_m0_10.yaml: bcbef1dda03c23a044c845c5b9c4ccf1620ba1746665301ce93d328784252a9c
    gait_p0_60_vy_p0_30_h_m0_10.npz: 903cb574f786eac9e422f338446fb3deb3a0f4ca9c3d6d3a2a26f6ad9f0329dc
    gait_p0_60_vy_p0_30_h_m0_10_fit.npz: 9d167d0d3d51dcd3247bb1ed18a8dd8df55973223c765a16b6c59ccdacc97425
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 0.8
  problem_key: 31a08b3ab0a60185
  stem: gait_p0_80_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4683.424499762467
    torque: 4503.80085960557
    posture: 179.62364015689786
  solve_time_s: 4.022495348996017
  iterations: 14
  sha256:
    gait_p0_80_vy_p0_30_h_m0_10.yaml: f90fa714daad3e4e3bd1912fc0fba58400a368677df5776b2d620e887c1210ab
    gait_p0_80_vy_p0_30_h_m0_10.npz: 6e1f64e88b7277b628ebc562b2fe904354e7385a8058631f46c5d0ac54a05d41
    gait_p0_80_vy_p0_30_h_m0_10_fit.npz: 892d4925db19018ecff09f431db6071c4aa9c09addaef26ecc1ea25f4b93da06
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: 1.0
  problem_key: a408101a1ef86e9b
  stem: gait_p1_00_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4847.776721585382
    torque: 4665.561910236231
    posture: 182.2148113491524
  solve_time_s: 2.9819812099958654
  iterations: 12
  sha256:
    gait_p1_00_vy_p0_30_h_m0_10.yaml: 0b1e8bdd991dd2198a106a54cf4c0f617e1266080bf40ffedb3b1d22ee811ef9
    gait_p1_00_vy_p0_30_h_m0_10.npz: f9e2da44f3176157c3dc2adc124d6f1c36b939d4cc9a99eadd1acaf711f81200
    gait_p1_00_vy_p0_30_h_m0_10_fit.npz: e1115b4d839c3c5fbe73fc2b1430d501bbe2c820602ddb9598c10877fc2827ac
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:32426
- speed_mps: -1.0
  problem_key: 6896e44c7b9a7011
  stem: gait_m1_00_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4348.500308355562
    torque: 4169.187302152339
    posture: 179.3130062032238
  solve_time_s: 3.403754105005646
  iterations: 14
  sha256:
    gait_m1_00_vy_p0_30_h_m0_05.yaml: f55e08751b4dcd10e9f75a08ab2fe5f78ae630962703f495bbd5d8196b2ff07c
    gait_m1_00_vy_p0_30_h_m0_05.npz: 7e5afb69894a0bc99fff89f4c3b6ebed318457d93f3f5e588402f39a84897f2f
    gait_m1_00_vy_p0_30_h_m0_05_fit.npz: 93cd76faccbec16f7cca2e5ab42e49c878fd5cf0838997872c7852780424cf40
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -0.8
  problem_key: 351902996da1769d
  stem: gait_m0_80_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4208.511842476233
    torque: 4033.026294588587
    posture: 175.48554788764667
  solve_time_s: 11.610337238998909
  iterations: 17
  sha256:
    gait_m0_80_vy_p0_30_h_m0_05.yaml: 1189d6785d3d710f187810133e81aeef93b95cc0252ced5e8c857cac2b5aecad
    gait_m0_80_vy_p0_30_h_m0_05.npz: d5d0b4497c84e8e603234d2d6c782441193416d16ee7a54192b26861b9b4b93d
    gait_m0_80_vy_p0_30_h_m0_05_fit.npz: f3316c2d6d01ab01772a40c2e885b93d1e04c02ce7a50e35f017b993a5f773d4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -0.6
  problem_key: 6a9c1d2f4adb4cda
  stem: gait_m0_60_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4118.67756779717
    torque: 3949.825910330669
    posture: 168.85165746650108
  solve_time_s: 4.893499158002669
  iterations: 17
  sha256:
    gait_m0_60_vy_p0_30_h_m0_05.yaml: c40a4db25d42b86ef799b2d9074059b42a2474685d083a83eaf8f433c0f80c4e
    gait_m0_60_vy_p0_30_h_m0_05.npz: 5a7758b4ea22094582dba8b823df1f807ebd7d6f11338b89db4510e1744970d3
    gait_m0_60_vy_p0_30_h_m0_05_fit.npz: 77c0bf2c05197570cbc48c837b93d5e41191478dbefc24f59db8f2f1d5347507
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -0.5
  problem_key: 8564c5e1dde3096f
  stem: gait_m0_50_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s, h -0.05 m
  cost:
    total: 4092.987519975659
    torque: 3935.176663930085
    posture: 157.8108560455742
  solve_time_s: 6.1626260170014575
  iterations: 27
  sha256:
    gait_m0_50_vy_p0_30_h_m0_05.yaml: cf9a5e838f65b910d96efdb1249bd55e8b10f53f34cdc983a625941fe9df8970
    gait_m0_50_vy_p0_30_h_m0_05.npz: bb2d5e6a0acdba83cc2bd3d354b2129ad3512167aa9fd44731faa2a17feef274
    gait_m0_50_vy_p0_30_h_m0_05_fit.npz: 8f461a8740a0098700f4285bbd9d0f84cd0a1459cbaeb40a531411674443e079
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:1306
- speed_mps: -0.4
  problem_key: 4748fcd7baee6bd6
  stem: gait_m0_40_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4142.406650466334
    torque: 4035.5741047585425
    posture: 106.83254570779121
  solve_time_s: 10.590663128001324
  iterations: 20
  sha256:
    gait_m0_40_vy_p0_30_h_m0_05.yaml: 14055dfd09e32b29d14624348c0d2dda27477488853f68b0f7c953c6913f2bea
    gait_m0_40_vy_p0_30_h_m0_05.npz: 73b77688b2f2a72e84f16964898e799c028085cd5da9f7a84d75706d447a4309
    gait_m0_40_vy_p0_30_h_m0_05_fit.npz: 7c4ee4676b63c1b0a9a379e5d6890f93001069bb7fc77b2e9631a1d18aa84628
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -0.2
  problem_key: 68ad234850f58d18
  stem: gait_m0_20_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4244.997341075043
    torque: 4136.126988891366
    posture: 108.87035218367649
  solve_time_s: 4.158005206998496
  iterations: 10
  sha256:
    gait_m0_20_vy_p0_30_h_m0_05.yaml: 379e8cf3f353c56b8d0609ab3d8e0429a5777ecc96cce2b614cc6070a26f1d95
    gait_m0_20_vy_p0_30_h_m0_05.npz: 552ef5573bcec78c76b4ec7ebb4e7e754747a6aabf5a5753e32a7dd4078c2108
    gait_m0_20_vy_p0_30_h_m0_05_fit.npz: 7351a8534b80e2351c382702d34d12ff975cf7b808041ae8ca934aa9e24cf566
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.0
  problem_key: df23a100c1b88551
  stem: gait_p0_00_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4294.20745878894
    torque: 4179.021508901236
    posture: 115.18594988770377
  solve_time_s: 3.6718145109989564
  iterations: 10
  sha256:
    gait_p0_00_vy_p0_30_h_m0_05.yaml: 3b6bd1231600ca424022b9786724d955bb6919e4c193297db53c903328e397c3
    gait_p0_00_vy_p0_30_h_m0_05.npz: 6f5bbe646a9c5c0ec4dd76d919439d989a2492932722ecb85e7c26455124a93b
    gait_p0_00_vy_p0_30_h_m0_05_fit.npz: e3fa918d841e6f212d9419144152607129c2808b937023fe7c1c9b2f03f4d81b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.2
  problem_key: 47ecbf357ac3120b
  stem: gait_p0_20_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4290.248235765082
    torque: 4180.007205870559
    posture: 110.24102989452365
  solve_time_s: 2.484377066997695
  iterations: 10
  sha256:
    gait_p0_20_vy_p0_30_h_m0_05.yaml: 7ee8c33feb4d7b963dc79584fd449c1780cf4f6c31abe9c501df0da6b74af4c1
    gait_p0_20_vy_p0_30_h_m0_05.npz: f0e70f63060e7634ce0fe65523d141bc4bfc98cf49c9818c7c9cc144fa3cd8f3
    gait_p0_20_vy_p0_30_h_m0_05_fit.npz: 92c6d8d538e524cae1f7062ec2f0729151cdab15a04df8aeee413488fa7f85ea
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 74847c07b8c68a09
  stem: gait_p0_40_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4232.382988340307
    torque: 4123.022544444293
    posture: 109.36044389601331
  solve_time_s: 4.992484732996672
  iterations: 19
  sha256:
    gait_p0_40_vy_p0_30_h_m0_05.yaml: d237e18d83cb9406721a4ed69d303f001ba0035cb5abccb957015ebb02b76a16
    gait_p0_40_vy_p0_30_h_m0_05.npz: e2664bda7c4beaa4f1497df1a2afcad37dfaaaf2fd196158091d796dba0253c8
    gait_p0_40_vy_p0_30_h_m0_05_fit.npz: 3205f32bb248ee45c6c7e43d704e076dde09c6482080e0d0b2f74e10e1e2048a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.5
  problem_key: aaa37aca528ba242
  stem: gait_p0_50_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s, h -0.05 m
  cost:
    total: 4202.368118716249
    torque: 4039.435721022118
    posture: 162.93239769413123
  solve_time_s: 6.172153065002931
  iterations: 28
  sha256:
    gait_p0_50_vy_p0_30_h_m0_05.yaml: 07b94d20ffc9e24d267a115aae467987753bd941d3e27ea4ed1ae4516579990a
    gait_p0_50_vy_p0_30_h_m0_05.npz: a7c96b4017e4200831f315073a3fc19f33b6407c700bb2c38f88de9486ebc400
    gait_p0_50_vy_p0_30_h_m0_05_fit.npz: febf088448c93b4bba4c720547cfa9d0bc776d2d365d7b125d8359716ec4552e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:1306
- speed_mps: 0.6
  problem_key: 145c4a9bd1cd90d8
  stem: gait_p0_60_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4250.201498531016
    torque: 4078.8923998454534
    posture: 171.30909868556265
  solve_time_s: 4.53099053799815
  iterations: 17
  sha256:
    gait_p0_60_vy_p0_30_h_m0_05.yaml: aaca9a16665eac483e1bd5effdecc479b7fcd46797a6fb2a44409cdb6b3a638c
    gait_p0_60_vy_p0_30_h_m0_05.npz: 6d6ad7fe3bf3af8e154f0fe8d138375162c7126219d58b0a519fdc5d16e0819f
    gait_p0_60_vy_p0_30_h_m0_05_fit.npz: 7b9b4d3d8c81af0dcbeafbcbb31220f8022e254b495dca2fd155bc801b6afdf8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 0.8
  problem_key: 6e35b3700af451b7
  stem: gait_p0_80_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4379.660860500155
    torque: 4203.216185106203
    posture: 176.444675393951
  solve_time_s: 4.63148109499889
  iterations: 15
  sha256:
    gait_p0_80_vy_p0_30_h_m0_05.yaml: c27473f7773838d9d7c6e786b925ffc3853f9ad916fb965e197ee18f38fce28f
    gait_p0_80_vy_p0_30_h_m0_05.npz: 9afc4114e08b1486443c62bff04cb7a3afae5e3a055d5b324fff8490a8b68055
    gait_p0_80_vy_p0_30_h_m0_05_fit.npz: 075707712f23c3c972c953657fde7dab9f0b0115e5f6608c6201be9388539773
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: 1.0
  problem_key: fa552cf974555221
  stem: gait_p1_00_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4542.8707097618135
    torque: 4363.3390125923015
    posture: 179.53169716951143
  solve_time_s: 4.796938531995693
  iterations: 15
  sha256:
    gait_p1_00_vy_p0_30_h_m0_05.yaml: 2c73a3dc9bffa063c52bd058c47bdb84af8d870225e7690db7b3046a89a1fc49
    gait_p1_00_vy_p0_30_h_m0_05.npz: ea92d19d7120e6c76bc3e52fdef6b4a807cee370d1fc8a3cf88fb3ae6be96a29
    gait_p1_00_vy_p0_30_h_m0_05_fit.npz: af06ba245b89927a218808dc1d9dd8da7d6f690e11346b76e2e74b6dabc0361c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:32426
- speed_mps: -1.0
  problem_key: 6957d7bae3621f3d
  stem: gait_m1_00_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.20 m/s
  cost:
    total: 4113.639478633418
    torque: 3942.9470797417935
    posture: 170.69239889162375
  solve_time_s: 3.6407371340028476
  iterations: 15
  sha256:
    gait_m1_00_vy_p0_30.yaml: 54c562c8b306459c7136ea65fdcdc4228da0c55e096a28d812dfab96c896a6db
    gait_m1_00_vy_p0_30.npz: a74196f20f2e40273582f133914d1c7c931d87479e048907252c7bfd71b182a3
    gait_m1_00_vy_p0_30_fit.npz: 4bf91d36aaf9a44ed11e5c6e897162caff58eafb96eac556df42e1d1f258847d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -0.8
  problem_key: 9cc1f75e6b129a88
  stem: gait_m0_80_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.20 m/s
  cost:
    total: 3955.6737743913573
    torque: 3786.8261171446748
    posture: 168.8476572466821
  solve_time_s: 9.392444833996706
  iterations: 17
  sha256:
    gait_m0_80_vy_p0_30.yaml: 0d1d2e16a33e1844ab7f4c5fda22a0f7ef098204ad3c6fda1a4ab0fa45d573e2
    gait_m0_80_vy_p0_30.npz: 7fb593eef24a91af2da199f0640de408a8b12eb8812472dd7ba5e367aaa9089e
    gait_m0_80_vy_p0_30_fit.npz: 9e56d46555fa80dc4cf7339607410621b0033999e5aae296280db6e2893338e7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -0.6
  problem_key: dc596e379b837e76
  stem: gait_m0_60_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.20 m/s
  cost:
    total: 3846.8855680982947
    torque: 3682.997126366266
    posture: 163.8884417320288
  solve_time_s: 5.355391891003819
  iterations: 15
  sha256:
    gait_m0_60_vy_p0_30.yaml: 5c81ef498d4805ce0fd94b070f85d590097222897cd6aef1a8ef9d2aee7c9ba0
    gait_m0_60_vy_p0_30.npz: da88ba212d1000b88b86776c0c2b4bf774914bbcde2aa333ea4693d02c1e50d3
    gait_m0_60_vy_p0_30_fit.npz: 15f96d2a8dc783aec405fe6e084de47f8587858de1b56ffcb45db625d35af6b4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -0.5
  problem_key: 90c5034412860dbb
  stem: gait_m0_50_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s
  cost:
    total: 3813.391200184873
    torque: 3660.7305769253217
    posture: 152.66062325955153
  solve_time_s: 7.300336574000539
  iterations: 33
  sha256:
    gait_m0_50_vy_p0_30.yaml: fab7ad87a3c7f5b8a4adaa999b5d227cfda310a369a9ba739d46ed291ca6f1a5
    gait_m0_50_vy_p0_30.npz: 9ea186e1181dae7000934850ecd35de330c8db4642d5eac1e18811e7649d574c
    gait_m0_50_vy_p0_30_fit.npz: dd343227ce7b0aa718eb9693fa1648aef9c6166937aa987c56e22f1760482fad
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:1306
- speed_mps: -0.4
  problem_key: b2fd8909f8b4f257
  stem: gait_m0_40_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.20 m/s
  cost:
    total: 3858.5783291896473
    torque: 3759.089361154456
    posture: 99.48896803519116
  solve_time_s: 8.413721627002815
  iterations: 19
  sha256:
    gait_m0_40_vy_p0_30.yaml: dbb3a7830eda4e409a1965298e4e1decfc1fbe0c1fe4579138a97245281e03de
    gait_m0_40_vy_p0_30.npz: d1c8ee5335185ae1109da71791d800ca5cb9029692e96c6d41501558bdd56388
    gait_m0_40_vy_p0_30_fit.npz: e0a7bbcb582479b152f8bc2412817855761c15a3c51c6c33398cbd1053176866
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -0.2
  problem_key: bc5869911d556c16
  stem: gait_m0_20_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.20 m/s
  cost:
    total: 3954.063258988832
    torque: 3854.672338593132
    posture: 99.39092039569952
  solve_time_s: 7.235809458994481
  iterations: 16
  sha256:
    gait_m0_20_vy_p0_30.yaml: 284b48264924d18627f04c93d7a17d608425217fc948acf44c8c92a9b40bfd5c
    gait_m0_20_vy_p0_30.npz: 46429c1754d3cdf06b61b77582973cf8da09b65a1ac58c5722c132d95b650e4f
    gait_m0_20_vy_p0_30_fit.npz: 1405caa5086dd71f205c08f9c47fae2b8f752b117db9c38c9172b8e3130364f5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.0
  problem_key: 52ad82325e7c9dfa
  stem: gait_p0_00_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.20 m/s
  cost:
    total: 3997.8272040679954
    torque: 3892.821831524638
    posture: 105.00537254335711
  solve_time_s: 5.19285459099774
  iterations: 14
  sha256:
    gait_p0_00_vy_p0_30.yaml: 139661499c647923bb49e7ddc7a3d4c0561a108670262cb6edbfacd75cc604dc
    gait_p0_00_vy_p0_30.npz: 347484b6c62f582508ea3e21787fe569a8299fb113f5f14f35e6299bbe2ed6eb
    gait_p0_00_vy_p0_30_fit.npz: 775bb6dcefd503a2e8064cf49500f2b3cea203dd595a8969651a324bf448f242
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.2
  problem_key: f4aae0d341af927d
  stem: gait_p0_20_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.20 m/s
  cost:
    total: 3986.3771917892645
    torque: 3886.19103589528
    posture: 100.18615589398395
  solve_time_s: 3.4127621699954034
  iterations: 14
  sha256:
    gait_p0_20_vy_p0_30.yaml: 5aa1cc8d9e59cb5e7bc1c98d1f30ed52ef168d2c265da1e0e0d05a2d1699b1c6
    gait_p0_20_vy_p0_30.npz: 55c42d192374eb9d3881489ea34c70e551b95634ad1b14edc1b585b5ccf5283d
    gait_p0_20_vy_p0_30_fit.npz: 23b5feffaf87473f17a398ea738cf73c10ded2e090bf8ab3b1e16088f907405b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 1b0090dd71e50a8a
  stem: gait_p0_40_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.20 m/s
  cost:
    total: 3921.4060452016456
    torque: 3821.411335080835
    posture: 99.99471012081038
  solve_time_s: 6.096076567999262
  iterations: 22
  sha256:
    gait_p0_40_vy_p0_30.yaml: 0d489cd875ac8a769c8b2ee873ca14699bf5a7e18356b2a90cf6d798f8575cbf
    gait_p0_40_vy_p0_30.npz: 58bfd9f8cbebfe9ec11c8066c8d5c8d7a419d49001b0825ea1686f0172ae0204
    gait_p0_40_vy_p0_30_fit.npz: 1c8cafc735e873c6edf9148a57aec1755a53ae415f07f54eecb11e0011b74c3e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.5
  problem_key: a998ed8c1623e052
  stem: gait_p0_50_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s
  cost:
    total: 3890.8022435940784
    torque: 3737.9747034079965
    posture: 152.8275401860817
  solve_time_s: 5.985370009999315
  iterations: 28
  sha256:
    gait_p0_50_vy_p0_30.yaml: c4572a9545629be6a023a1e87ddbb1aa357f0e759c719e6350ad991697fd2aee
    gait_p0_50_vy_p0_30.npz: 5bd418e0c24fc0cad185b37dd255103e000be429d966bc2e982c8617c81f5a95
    gait_p0_50_vy_p0_30_fit.npz: a94def89cd8aacdefa8e3e7b6d934e85428889bc4533c7516ea376a831489d23
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:1306
- speed_mps: 0.6
  problem_key: e6b820719b45aee6
  stem: gait_p0_60_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.20 m/s
  cost:
    total: 3940.2527071153763
    torque: 3775.774636490808
    posture: 164.4780706245686
  solve_time_s: 4.863760530999571
  iterations: 15
  sha256:
    gait_p0_60_vy_p0_30.yaml: 86fc09949fb5e9a6021d8c8e76b13bc15591c3c1fdbacb67fb3a04a95c142a0c
    gait_p0_60_vy_p0_30.npz: 83aae03c36bf7416f67d00948d79e27a4b98129bcb8747f0f80f6865c7eefa5e
    gait_p0_60_vy_p0_30_fit.npz: 368ac21643b9f8898633f6130d72871761ed741a8dd881344ace88eff76ebe38
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 0.8
  problem_key: 29a526ed04b0b694
  stem: gait_p0_80_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.20 m/s
  cost:
    total: 4082.5837764338257
    torque: 3911.529540832661
    posture: 171.05423560116495
  solve_time_s: 4.130108895995363
  iterations: 17
  sha256:
    gait_p0_80_vy_p0_30.yaml: 84ecc67c84c672d3a9bfaf9ed60260573fd8795732e649e6ae6678d6b216ec37
    gait_p0_80_vy_p0_30.npz: f334b9718721e9420aec4c11a1c8d41850be2924e93a9247e587bfa6a850e708
    gait_p0_80_vy_p0_30_fit.npz: 0c017f956481c29179c34047d29c3c1859049ca2796ab187625f8b786db4905d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: 1.0
  problem_key: b99f65b7d0fa7ef2
  stem: gait_p1_00_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.20 m/s
  cost:
    total: 4267.587845578833
    torque: 4090.8852472246454
    posture: 176.70259835418761
  solve_time_s: 3.9483384109989856
  iterations: 14
  sha256:
    gait_p1_00_vy_p0_30.yaml: 0f1299d51aadab392dcdf1b047b7cf60cc92e1194695a8d05063a1d0dc810f85
    gait_p1_00_vy_p0_30.npz: 758d77541bbc3b9011de715534eaca1bff325da5e928c19780837bf1b2a91424
    gait_p1_00_vy_p0_30_fit.npz: 33c3bcd59372104b889d6d17a81deb0529e8a5aa4d0ce196e3e6f5ff042acad2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:32426
- speed_mps: -1.0
  problem_key: 4bd55f4ec9f94143
  stem: gait_m1_00_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4552.139798110797
    torque: 4380.516459583434
    posture: 171.62333852736265
  solve_time_s: 5.502818269000272
  iterations: 15
  sha256:
    gait_m1_00_vy_p0_30_h_p0_05.yaml: 4e11c46783109ccf798a8ab57ad63ca5545f62c411e9a31a304816c8f94faa1b
    gait_m1_00_vy_p0_30_h_p0_05.npz: f850d8ef9ba8a01310ac5620cacaa5d1849042f261f11b544d5b7164f337b173
    gait_m1_00_vy_p0_30_h_p0_05_fit.npz: 2ad89701893e56a9c0cdaf3be166794a7533ac5fa9c6d10bd8cfef1a11bccf13
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.8
  problem_key: fda8e61c339f2bf9
  stem: gait_m0_80_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4400.576284392097
    torque: 4230.11154405471
    posture: 170.4647403373864
  solve_time_s: 13.333040743003949
  iterations: 22
  sha256:
    gait_m0_80_vy_p0_30_h_p0_05.yaml: 244427a15e88aa2de5f7c0864a0cad6ed089d0e5ccf167ef6afe6005627f9529
    gait_m0_80_vy_p0_30_h_p0_05.npz: 96a4c8a30b5088e57e51291a0df9f261e6e496b4dbdf545854f80694cb8ad1ab
    gait_m0_80_vy_p0_30_h_p0_05_fit.npz: 2b81f39228ef4026b037b476e85ad10dce5231ebf8e9e1575974b6be5190092b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.6
  problem_key: dfec4e6994ef52e1
  stem: gait_m0_60_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4295.619189697571
    torque: 4129.707705425673
    posture: 165.91148427189762
  solve_time_s: 7.312809889001073
  iterations: 17
  sha256:
    gait_m0_60_vy_p0_30_h_p0_05.yaml: b361ab7c355789b392a3f67ef2a73ff70805e17edd8c1989079e620e1ad0233d
    gait_m0_60_vy_p0_30_h_p0_05.npz: bd3064c5cef85851cd0850c5f29b722fb0eaf0c5892e9f7967c21fd3cf92d2fd
    gait_m0_60_vy_p0_30_h_p0_05_fit.npz: 7d93669e2cf7537d810043c2701fc2d64a0e305147c40da447dcea37ddbdcb77
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.5
  problem_key: 3a11e6e55b384a8a
  stem: gait_m0_50_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s, h +0.05 m
  cost:
    total: 4262.36699625158
    torque: 4107.291682111513
    posture: 155.0753141400665
  solve_time_s: 6.267288258000917
  iterations: 29
  sha256:
    gait_m0_50_vy_p0_30_h_p0_05.yaml: d03aa7df0784d2ad845391c29f2dc8afdc271f81f9a0a480f5db95b7396ef8d6
    gait_m0_50_vy_p0_30_h_p0_05.npz: 0f3aef886521bf7d1dd005879aeaa01eda76c31fd470aa86ef2e6ec66ed3981b
    gait_m0_50_vy_p0_30_h_p0_05_fit.npz: 3ff41416056b0cbb211259d8670a984adb6c55a2febcaf49316c3a5638102a1a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:1306
- speed_mps: -0.4
  problem_key: 7059d54be9ca4cd6
  stem: gait_m0_40_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4298.215040595522
    torque: 4190.789199154548
    posture: 107.42584144097344
  solve_time_s: 10.434478421004314
  iterations: 19
  sha256:
    gait_m0_40_vy_p0_30_h_p0_05.yaml: 626b277272df29905ac275de783d7bcd8ddb4c5d1f0dfa422ef7e85aceddaa0a
    gait_m0_40_vy_p0_30_h_p0_05.npz: 33f6621bb26cd9b56727a7cc31335632ed284fd42a695a11a8159bc56bd53702
    gait_m0_40_vy_p0_30_h_p0_05_fit.npz: d319b5210ef6d223f005ff9d1468b7cafd05bdda530044d2692eb1d309b4f285
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -0.2
  problem_key: 77a803530f2fb4ce
  stem: gait_m0_20_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4384.247888490483
    torque: 4275.713629637758
    posture: 108.53425885272598
  solve_time_s: 4.317765708998195
  iterations: 10
  sha256:
    gait_m0_20_vy_p0_30_h_p0_05.yaml: b8d895e03f7ae6a8650815f3b6b0e11ce372f8c8347d961a87a0c61148cdb270
    gait_m0_20_vy_p0_30_h_p0_05.npz: 4ac1a6e6874deb78f33a763747087fb42ca4604f5f634c67535d20aa1b2dc3d9
    gait_m0_20_vy_p0_30_h_p0_05_fit.npz: a38b0e79a3d1925b117998fdf33be68d038576d4bb6c6d62a008b2860b634da5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.0
  problem_key: 1447b7c6afe45ca5
  stem: gait_p0_00_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4423.306508248484
    torque: 4309.1100432198
    posture: 114.1964650286834
  solve_time_s: 3.7000710490028723
  iterations: 9
  sha256:
    gait_p0_00_vy_p0_30_h_p0_05.yaml: a71aed1f078501249ed131acdbf0079d09b1db056ee3be3783cdd71d91a41e14
    gait_p0_00_vy_p0_30_h_p0_05.npz: 6a6794500278e86d1d952629413eb6e6c196e69aa232a301e5043befc944bf16
    gait_p0_00_vy_p0_30_h_p0_05_fit.npz: 8360265b82724c73bf62741a6db293e8b6bfaa647d858a8a0ebf9339d5b313b2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.2
  problem_key: dbe96ab508a8c8f3
  stem: gait_p0_20_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4414.038865176628
    torque: 4304.720351268716
    posture: 109.31851390791331
  solve_time_s: 2.18014542900346
  iterations: 9
  sha256:
    gait_p0_20_vy_p0_30_h_p0_05.yaml: 886e097c73eabdbc02cdb56c322fc16a4c12d80d87bbc4677855f27020211bde
    gait_p0_20_vy_p0_30_h_p0_05.npz: 934a2b80e0536687a7df075644568dce5faec16d7a4f5d89d6adf4c75145af54
    gait_p0_20_vy_p0_30_h_p0_05_fit.npz: 02f9d5693bdae441ab24b27f9e8cf1c1a2614faad622b7f354d61e6028ebbe70
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 6275582ce03e9b21
  stem: gait_p0_40_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4356.870450513456
    torque: 4247.445620438557
    posture: 109.42483007489855
  solve_time_s: 5.944382816000143
  iterations: 20
  sha256:
    gait_p0_40_vy_p0_30_h_p0_05.yaml: 880c3d25fbbdc405310ce00c2b7b7fcdb094068ad45456a05f2c80bc8e7c10f1
    gait_p0_40_vy_p0_30_h_p0_05.npz: e77c28f5c0f534c1e7ba512158dfddd571ac11f55d76d6625184c685f7fe155b
    gait_p0_40_vy_p0_30_h_p0_05_fit.npz: 2d12a8dc18a8d1a6d544c17ed392f67c06d92d9cb33374988891ff6899107377
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.5
  problem_key: 9e6afeaeca977c5c
  stem: gait_p0_50_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s, h +0.05 m
  cost:
    total: 4335.939045272577
    torque: 4178.042188504087
    posture: 157.8968567684895
  solve_time_s: 8.147810622998804
  iterations: 31
  sha256:
    gait_p0_50_vy_p0_30_h_p0_05.yaml: 66ecde0a46914569bfc1ae3aafc40b95a2bc2a7369347b8f7ee8e0f90ed75df3
    gait_p0_50_vy_p0_30_h_p0_05.npz: 021d7a33886086e28f25de8410c0b78a7c8d2844df2e0e24da3dbeff7fe1de6b
    gait_p0_50_vy_p0_30_h_p0_05_fit.npz: 2d476786ee082bbd996ae30f05df41d51f2262a890b9d667d887f76cbc210ef1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:1306
- speed_mps: 0.6
  problem_key: 81a698bf43466814
  stem: gait_p0_60_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4383.908078245042
    torque: 4214.269252129606
    posture: 169.63882611543664
  solve_time_s: 4.5278801239983295
  iterations: 17
  sha256:
    gait_p0_60_vy_p0_30_h_p0_05.yaml: 5792dd5276440c5d6023cdd5d6e4bd8b7260891ccf5749004aecdcedb966279d
    gait_p0_60_vy_p0_30_h_p0_05.npz: a57aaa58efbf439fd638ed25edcc1f4f896e0d64f957632d987bdf9bfa890f9e
    gait_p0_60_vy_p0_30_h_p0_05_fit.npz: e4c0fd31fab70c99f3adf19fcf283fb8291169725a4940d8a6c3b1b6626e8958
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 0.8
  problem_key: 376b32292b8298a2
  stem: gait_p0_80_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4519.906773502064
    torque: 4339.951360073135
    posture: 179.95541342892892
  solve_time_s: 5.903534461998788
  iterations: 22
  sha256:
    gait_p0_80_vy_p0_30_h_p0_05.yaml: 3573282d185f75dfa3e49411ca62c8ddb97f5ba1153b64d77813157b8564b0a8
    gait_p0_80_vy_p0_30_h_p0_05.npz: 927878c6d90a2f3a7589b37d21e874bbf12e8ca873d838a2517c50008c1721ff
    gait_p0_80_vy_p0_30_h_p0_05_fit.npz: 5c922313e3961eafae6776465deefd169671b185d14f5817080fef886a6b7d63
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: 1.0
  problem_key: e63dddacf558932f
  stem: gait_p1_00_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4698.250665518504
    torque: 4511.74124189348
    posture: 186.50942362502377
  solve_time_s: 4.042912641998555
  iterations: 16
  sha256:
    gait_p1_00_vy_p0_30_h_p0_05.yaml: eea06826b92a8118699f434560200c60cfae9b818239f2e69073f26fbe01863c
    gait_p1_00_vy_p0_30_h_p0_05.npz: 36c080c964003b840e08f5eff481ee413d35eaefc10ac9e8a174d0f65355ceb6
    gait_p1_00_vy_p0_30_h_p0_05_fit.npz: 47ae83da4e5bcce882f0fbf4012f8c04e298da56106ac6d217b190ad22a638e8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:32426
- speed_mps: -1.0
  problem_key: 83abb29cf02936b0
  stem: gait_m1_00_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4972.757373420769
    torque: 4799.4891013885
    posture: 173.26827203226975
  solve_time_s: 9.055483007003204
  iterations: 13
  sha256:
    gait_m1_00_vy_p0_30_h_p0_10.yaml: be9a47b47dd699c32973f069732e9092d6a92ca7e2e2e480ea47d81d3258fd67
    gait_m1_00_vy_p0_30_h_p0_10.npz: b0d2dcddbe723b65e799da964c5d6252dd1ffb79e3ec6a36c5882484d04226a7
    gait_m1_00_vy_p0_30_h_p0_10_fit.npz: e3b08fe84d0ac808a64e9d4f26edbd2561fc6acaa3e413d5edfcd79db1e337d2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.8
  problem_key: a3e05cc127934707
  stem: gait_m0_80_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4824.690508512782
    torque: 4652.769031575327
    posture: 171.92147693745494
  solve_time_s: 4.5150910270021996
  iterations: 18
  sha256:
    gait_m0_80_vy_p0_30_h_p0_10.yaml: 023453ad72f3ac25c107bef7246c9b988f1a8876b133bc0c5c81027f6f95a3d3
    gait_m0_80_vy_p0_30_h_p0_10.npz: 808fc37f122ee52b6733b5830c5b6ef8195aee79f061ff8054ebe4728897a309
    gait_m0_80_vy_p0_30_h_p0_10_fit.npz: 45532b7493af005c532fd9eabd575b9e3e650058903b9505ddcffea1279fc150
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.6
  problem_key: c5adea863cf3aa47
  stem: gait_m0_60_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4722.840347117194
    torque: 4556.277443928073
    posture: 166.56290318912147
  solve_time_s: 4.952229731999978
  iterations: 15
  sha256:
    gait_m0_60_vy_p0_30_h_p0_10.yaml: ca331a8356535f9cd49c349de20c7e619667ba67bf60490e1a060c01891f29f4
    gait_m0_60_vy_p0_30_h_p0_10.npz: 1517cd66aaa7c1e13be90813ef62f6eecd5fdfbfa335dfe09428beb26bbd6c01
    gait_m0_60_vy_p0_30_h_p0_10_fit.npz: b6ede22d40f67b839deea7a71601ebb5c9cc20e28bb65f078533c0980b970b63
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.5
  problem_key: 04b7ce2159259e24
  stem: gait_m0_50_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s, h +0.10 m
  cost:
    total: 4690.931564889626
    torque: 4535.58315200582
    posture: 155.34841288380687
  solve_time_s: 6.807277175998024
  iterations: 32
  sha256:
    gait_m0_50_vy_p0_30_h_p0_10.yaml: 1812376091e7608d46e4f06ceb4dab8f31cdf633ef3add6a33dfb7e62030e730
    gait_m0_50_vy_p0_30_h_p0_10.npz: eb84ab32afb44c9009f483b2ef83f9eb3113162689ec52a198df104d1e149937
    gait_m0_50_vy_p0_30_h_p0_10_fit.npz: f52c1543a0cb3619612e5976f6a235cc1a5eccd1e2246a818e170652d58a9aa0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:1306
- speed_mps: -0.4
  problem_key: d1a746399d79ae7f
  stem: gait_m0_40_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4721.995936391104
    torque: 4609.914719649528
    posture: 112.08121674157606
  solve_time_s: 9.291713334001543
  iterations: 18
  sha256:
    gait_m0_40_vy_p0_30_h_p0_10.yaml: ff53025079d3cf1ceb5ef0dd41ebee6a414c247768472f4aa917c320cb7d0a26
    gait_m0_40_vy_p0_30_h_p0_10.npz: ee01fe5f01a1afc0d8ca6fee9fd946bcf2e7cc27bf7b0092f4a5b3ef31c542df
    gait_m0_40_vy_p0_30_h_p0_10_fit.npz: d6bbef98cfcf716cbac96d41d1174d0a5538bc2e242527b1ca5edb08cce58105
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: -0.2
  problem_key: de0a63f27bea5651
  stem: gait_m0_20_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4808.246798532045
    torque: 4694.1570585805675
    posture: 114.08973995147716
  solve_time_s: 4.461414453006
  iterations: 10
  sha256:
    gait_m0_20_vy_p0_30_h_p0_10.yaml: ffba14db710f3730a7b8f71bd7e8fbfcf1f5bc3550097928b86c0e357bb03a3e
    gait_m0_20_vy_p0_30_h_p0_10.npz: 64650b36374f81dbde09c33ad838696b6fec0d5d114d0fb950be67e865c825c1
    gait_m0_20_vy_p0_30_h_p0_10_fit.npz: d9ec39984d657baff9fed5fd06f7819462c5ee92351bb21adbfb214bf6b15cb9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.0
  problem_key: 4525d08eb9102a33
  stem: gait_p0_00_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4848.669242931062
    torque: 4728.266507770677
    posture: 120.40273516038468
  solve_time_s: 4.161073481998756
  iterations: 10
  sha256:
    gait_p0_00_vy_p0_30_h_p0_10.yaml: 50cf705c6b032ebd34c925cb9be518064ce73efce54fd6b3a4158c0659039a37
    gait_p0_00_vy_p0_30_h_p0_10.npz: 6cd2c86d0f08aa5d3b27e78708e11f023ad49b459c0717619959e0322bb9b560
    gait_p0_00_vy_p0_30_h_p0_10_fit.npz: 4f6b02c90bbc654771f5e77e6b55ebe78fc56800465d63cfb4eedf4847be7494
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.2
  problem_key: d1960b81db778404
  stem: gait_p0_20_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4839.936073921912
    torque: 4723.905755573675
    posture: 116.03031834823665
  solve_time_s: 2.533173498006363
  iterations: 10
  sha256:
    gait_p0_20_vy_p0_30_h_p0_10.yaml: ad5815fd1b38ec478d8e937c309313684b769c6bb134e6a24843ede294e8ab41
    gait_p0_20_vy_p0_30_h_p0_10.npz: d066a7f654b958fe3b49e17137e80aa38ee871275a511490867caa274292edc2
    gait_p0_20_vy_p0_30_h_p0_10_fit.npz: 402e17a50d6543f0cddba7f9bf19eb92d811f52f2ca700ac8301f3d20081c636
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.4
  problem_key: 3096e408fac1e689
  stem: gait_p0_40_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4783.913692946489
    torque: 4667.042225951327
    posture: 116.8714669951618
  solve_time_s: 5.371730225000647
  iterations: 19
  sha256:
    gait_p0_40_vy_p0_30_h_p0_10.yaml: 6692f13038a74d35b5a4de461e7518826191cc4cb34c3be865ec2ceba8d4b259
    gait_p0_40_vy_p0_30_h_p0_10.npz: 4bc943aed4107da83925cc1bc1d6b35d765849b537a47e8545c4346c5b15a775
    gait_p0_40_vy_p0_30_h_p0_10_fit.npz: 970b1e26720a5489ae6636ed091f1d564ba0af7ca585efac96fb439add642331
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.5
  problem_key: 16873805d051c463
  stem: gait_p0_50_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s, h +0.10 m
  cost:
    total: 4769.6313488375545
    torque: 4608.365011223081
    posture: 161.26633761447368
  solve_time_s: 7.018571303997305
  iterations: 31
  sha256:
    gait_p0_50_vy_p0_30_h_p0_10.yaml: a574e99ee410b92f4dee5aa225b14ce8ba67d37e253609bffd0f94c2cb39e569
    gait_p0_50_vy_p0_30_h_p0_10.npz: e31093a71c0b8381f4b028bd55e93449a97d360c8b5fba49c7979901a90a21ae
    gait_p0_50_vy_p0_30_h_p0_10_fit.npz: 1e810097ddd38e7cf4b0e030499fc2d2bea57d2215f3ab7b85d69a59bb031a18
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:1306
- speed_mps: 0.6
  problem_key: 89e12f2b7372be39
  stem: gait_p0_60_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4816.360505190098
    torque: 4642.901934145929
    posture: 173.45857104416945
  solve_time_s: 6.07916490000207
  iterations: 17
  sha256:
    gait_p0_60_vy_p0_30_h_p0_10.yaml: a900b9219cce8647bdccb9e492ed28faae3e5729b10394121c1a4df4d1c6dd18
    gait_p0_60_vy_p0_30_h_p0_10.npz: 092f12fe56a559890fdee25b3d6d9a2f7ee8558c7dafef809ce9ccc3186d52fb
    gait_p0_60_vy_p0_30_h_p0_10_fit.npz: 9e5f8557ddadb4ac7c9e236afee359decfd1b9a5a4ac1578ec5c7b6e18614b56
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 0.8
  problem_key: ceaf31fdb63a45e4
  stem: gait_p0_80_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4950.0505790631505
    torque: 4764.867752641946
    posture: 185.18282642120377
  solve_time_s: 5.082301540998742
  iterations: 18
  sha256:
    gait_p0_80_vy_p0_30_h_p0_10.yaml: b6fb2711e8aea9642a98992d9d5bbf8a89ff37b4caf84cc8586a7b3c1469dff7
    gait_p0_80_vy_p0_30_h_p0_10.npz: 4bf4fbad5e71054c005abed486b74bee5f790c7d36790537960b0350e985bcaf
    gait_p0_80_vy_p0_30_h_p0_10_fit.npz: 3f16730bd2c14a9062c741ad666504c23220f9785054d7ac9e17f615b7eaefb9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:32426
- speed_mps: 1.0
  problem_key: f4feabf99accaa7e
  stem: gait_p1_00_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 5125.924396960647
    torque: 4931.252697603417
    posture: 194.67169935723
  solve_time_s: 4.675909232006234
  iterations: 19
  sha256:
    gait_p1_00_vy_p0_30_h_p0_10.yaml: 19e7654f173d7691d1c673c14e6ad22f3bbec1554ff29802b9883335f18b8cc0
    gait_p1_00_vy_p0_30_h_p0_10.npz: 19ad20e0838302db754611be1917b9896818c4d77ebc2662eae8026f7f16d889
    gait_p1_00_vy_p0_30_h_p0_10_fit.npz: e307319553bd20d7cfb24d6feeb87c40c7577fd57f73c14567c5d8aeb28a7c44
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:32426
