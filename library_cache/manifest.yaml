format_version: 1
entries:
- speed_mps: -1.0
  problem_key: a5fca593b540d257
  stem: gait_m1_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.90 m/s
  cost:
    total: 3948.232461683721
    torque: 3832.1530601682607
    posture: 116.07940151546
  solve_time_s: 4.613215911000225
  iterations: 21
  sha256:
    gait_m1_00.yaml: b93eb9483708bbe3f297314f5a6610bd32800c3d12c785ab4a5bfdbd406ebd3c
    gait_m1_00.npz: feb4417d2df7be0d9901adaabbd7ae02da8f03af14b1f895d57eaf9375829775
    gait_m1_00_fit.npz: 37b3bac51f5d277cdd598916b86e6a4c2b0bbdb0430d897d62d820ce7f085ea1
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.9
  problem_key: ac1bff7bf31ff3b8
  stem: gait_m0_90
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 3849.2110844172166
    torque: 3733.1584133123315
    posture: 116.05267110488514
  solve_time_s: 2.242738774999907
  iterations: 17
  sha256:
    gait_m0_90.yaml: f84c0f04170ae91dee3d32435766db9736992f1daba7af15990c5f1f29afe157
    gait_m0_90.npz: 8a8987bb32752a3c1d912e3f9325aa13ac3a5352c62c3b973756feb5887888b1
    gait_m0_90_fit.npz: d61988b38a5a2e140893f5727f59b9849316b443ec120fee278bb74b357ed126
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.8
  problem_key: 48b4115d6379af20
  stem: gait_m0_80
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.70 m/s
  cost:
    total: 3761.7765608743116
    torque: 3645.987322696651
    posture: 115.78923817766066
  solve_time_s: 2.265757420999762
  iterations: 18
  sha256:
    gait_m0_80.yaml: 3ed0d93cd3b1a58b34fa4fd270752140aa78bb34229015d55c27f0ad18a69c71
    gait_m0_80.npz: bae2fc394acdcf9743014254b7daa4a48f2032513fb3990875bd6cb702db38f9
    gait_m0_80_fit.npz: 4550460001be9db8dcfa3de6bb082437481ba7741301878732533a8e22cc1604
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.7
  problem_key: 469c5c1daba0a556
  stem: gait_m0_70
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 3685.3648162996
    torque: 3569.733221842578
    posture: 115.63159445702179
  solve_time_s: 5.053666353999688
  iterations: 37
  sha256:
    gait_m0_70.yaml: 51c54262b7b4bbdb6d1cc0b3aa26cd08bc8362ef6f9d374dc4bcd53f0f187571
    gait_m0_70.npz: 6ef722718e10b99b2b5b06e02e474d1eea0a2cdb662773546caec36626715caf
    gait_m0_70_fit.npz: f5649e895f5822ee579efdf65ff45a376e5b36e764cdbc942f1c5580859418ed
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.6
  problem_key: 8f9c8447ca58655b
  stem: gait_m0_60
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s
  cost:
    total: 3622.5252296320746
    torque: 3507.1036663633417
    posture: 115.4215632687327
  solve_time_s: 8.076190451000002
  iterations: 42
  sha256:
    gait_m0_60.yaml: cf012bfe0e96750cee1f4971433fed5052aa232d857fe6b296f17e9bfca1d75e
    gait_m0_60.npz: 7de5a9e858d735be9b9e8908cdd0f3a99bf3e61f7b59b6d35d74d65853078058
    gait_m0_60_fit.npz: 531cb93eea1f4a1badced689042848746ccf98a8a4c971a96f2c3356aeff70e2
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.5
  problem_key: 2c47adcd30bf7c87
  stem: gait_m0_50
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 3572.279877542836
    torque: 3457.648113917256
    posture: 114.63176362557991
  solve_time_s: 3.9764831769998636
  iterations: 30
  sha256:
    gait_m0_50.yaml: 5fc61ab6a647590a0b35472780b0dc2eef887e999e080fe2771f3626e2701120
    gait_m0_50.npz: a0137045abaab02049c971a097a174fbb8216d7b69e09427dd27c64f5b452c58
    gait_m0_50_fit.npz: 3e38092202b35297750a5b126b76364aa55d66e4dcff5e124dcdec00807449e0
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.4
  problem_key: 9927bb5855ee924d
  stem: gait_m0_40
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.30 m/s
  cost:
    total: 3534.0801233898596
    torque: 3421.6260405959683
    posture: 112.4540827938911
  solve_time_s: 3.303306586999952
  iterations: 20
  sha256:
    gait_m0_40.yaml: f5dcb98b5301028d8a2b8f495072858ec66495a0af25147e3bbe39cec831a6ab
    gait_m0_40.npz: ada5d6259f59a79c25cd14e248396b9360c4c451de7408e7bd9463c5994a28f0
    gait_m0_40_fit.npz: 3b6f2409efb1228b48b4039b74384147f5003fa410b75ebba283570fe29f45c3
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.3
  problem_key: eb0731236fda6803
  stem: gait_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 3515.8735812732666
    torque: 3428.853498415988
    posture: 87.02008285727861
  solve_time_s: 2.5792335750002167
  iterations: 20
  sha256:
    gait_m0_30.yaml: 3daf1bd6edbff7c4189bd91b42d201b206bb8e364d53c8ec86f2f2d543181ceb
    gait_m0_30.npz: b47bba543ec84c20da0821011394f89b1b0b431444545c1a9d5151b855f68c8f
    gait_m0_30_fit.npz: 870d608504ecf841992c5920fde281544061b44a88ce50cef15ee2a41157a56e
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.2
  problem_key: e6add841c8883910
  stem: gait_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.10 m/s
  cost:
    total: 3515.9959926891775
    torque: 3444.540374006217
    posture: 71.4556186829605
  solve_time_s: 4.449612005999825
  iterations: 34
  sha256:
    gait_m0_20.yaml: 48fba7d82f1aa9a909c3ee9956b88ea11b926b061a06c40c57d4745bd8ed511f
    gait_m0_20.npz: e6ece0c05e48bcf2a73ee1d206b7e4fed8388cfaee19518a93b91b399570a905
    gait_m0_20_fit.npz: 9a9333f31641df49fa3dbd06a056f1d68974e2b6d21190d80e65764872009c26
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.1
  problem_key: 04adc7e5d990b231
  stem: gait_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3519.4851840565634
    torque: 3454.6707439910365
    posture: 64.81444006552707
  solve_time_s: 2.6444350749998193
  iterations: 20
  sha256:
    gait_m0_10.yaml: a0b8fc51f72a1588aceed63ec297b4596ac5c8495f17f72ef1da9883fa59ffd9
    gait_m0_10.npz: c78d803f4432d6342ca3652c82cc8829cb28338efd278557e65b135367e4f66f
    gait_m0_10_fit.npz: 4ef9d7663d07af1247dde5c59bd41a0a253b3b93e671d8ac0c3f20c5c4a85d9a
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.0
  problem_key: e88b5c23ad539d87
  stem: gait_p0_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: cold
  cost:
    total: 3522.4764960054827
    torque: 3459.070042721311
    posture: 63.40645328417163
  solve_time_s: 10.29305127499947
  iterations: 58
  sha256:
    gait_p0_00.yaml: 17e5ef97379dddcef72e2c964be54465c4180b8c513ab42f47bb605b66146f12
    gait_p0_00.npz: d34001a62dc7b5c93fe7482277a7563b60a5415db340ccf6d7bc359f84586f89
    gait_p0_00_fit.npz: d186532fe08f4a507f7495ac9b555f26b86bb6afc84227f1fd130fde8bd9c102
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.1
  problem_key: 85952c940a29cfb2
  stem: gait_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3523.4981042279965
    torque: 3457.3693098954755
    posture: 66.12879433252093
  solve_time_s: 2.587715377999757
  iterations: 20
  sha256:
    gait_p0_10.yaml: 65a9caa0d555e49336ffee20d74c2ce9f37f1fc75e0752777ce72b3834a5eafe
    gait_p0_10.npz: 1479f8f2e3f2830847b0904d3e7b0facf12e4352e348d54c2ab3661cf4725e7f
    gait_p0_10_fit.npz: 20881b39a8ce8a7261aa6c4c9cb0f6953b5692d65fcade6661cb2dac363228d1
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.2
  problem_key: 9887070ac0834998
  stem: gait_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.10 m/s
  cost:
    total: 3523.2853103519415
    torque: 3449.1929471309804
    posture: 74.09236322096089
  solve_time_s: 5.201666337000006
  iterations: 37
  sha256:
    gait_p0_20.yaml: 8ada67eff11803d0f0ff881acd8ae51218be2e36ef8c622ed6cdeb850c1c7ddc
    gait_p0_20.npz: d89e9bb7fba30ab049e56aecd735dc2bb3036dfff54524be885acd603d484f3d
    gait_p0_20_fit.npz: 331160157474b52cb7b9d20e1dd1490aa04f2656be2ba79f1ec9fa8a91571bb1
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.3
  problem_key: 49618e52fd9f9cf9
  stem: gait_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 3525.8081665633026
    torque: 3435.0551245286542
    posture: 90.7530420346482
  solve_time_s: 2.747751021000113
  iterations: 23
  sha256:
    gait_p0_30.yaml: adb33768fb5eaa727891dcfd3adc3f19b61f18df2227389bfbe3f5856df67ab8
    gait_p0_30.npz: d59c8189f2edbdedc7ccb0b84817033afcffe160bf7cdf1fa229b388c2164e10
    gait_p0_30_fit.npz: ec35a0c532297cafde9cae80daae91dcbac9ea5b41deecf53008bcc9492090c0
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.4
  problem_key: 9f8d494488c2ec59
  stem: gait_p0_40
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.30 m/s
  cost:
    total: 3546.974441698334
    torque: 3432.459057235506
    posture: 114.51538446282805
  solve_time_s: 4.164165491999938
  iterations: 32
  sha256:
    gait_p0_40.yaml: 8fe166bf86467f6df3e66bc564b5efc5fac3bda0bf9a5aa16ac4783d9878335d
    gait_p0_40.npz: 62ac6fa3d1fdf490b323e7b293373ca99d68869ab778338ef50e769bde30d14a
    gait_p0_40_fit.npz: 5131aafb741a64df672f374abeab8585b791430c4c8badc746a546c6a756b524
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.5
  problem_key: ca031f220737231d
  stem: gait_p0_50
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 3586.6910204643427
    torque: 3467.7153697463023
    posture: 118.97565071804047
  solve_time_s: 3.1376221460000124
  iterations: 22
  sha256:
    gait_p0_50.yaml: 4d0dee8252f2adfc160cbd0b43bb4bc56dc80c95274d1104a989bb6af089d8b7
    gait_p0_50.npz: 5e8df1af7399c441404b1168eba450b2998a4d7ce9888468bf9539252193a79b
    gait_p0_50_fit.npz: fe442d8f8b82d81dd5aee25b93271cf1c1ebb6c0f37d4494a841f49ed1a1d726
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.6
  problem_key: c1a408208b6ac95b
  stem: gait_p0_60
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s
  cost:
    total: 3639.5417811189254
    torque: 3518.1013439293342
    posture: 121.44043718959105
  solve_time_s: 4.802842045999569
  iterations: 35
  sha256:
    gait_p0_60.yaml: d62719be7eaf596e0e861a8bc0d4534a97e6f49278832e3b9cd791a9c19f60ce
    gait_p0_60.npz: ac9d5464f1b8f755088358053d573db0cf6b71c9a74c0625a10ec4772acd1fce
    gait_p0_60_fit.npz: 949be9d655eec250b5654f82df948938ae6cb461b3254bde38fc0f5c0c694974
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.7
  problem_key: e97b7c31d628dc29
  stem: gait_p0_70
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 3705.7451056536524
    torque: 3582.1126107488785
    posture: 123.63249490477395
  solve_time_s: 5.779718722000325
  iterations: 36
  sha256:
    gait_p0_70.yaml: 8b36cc80f6a1f4c7495bcc09a5f4345791bd258bf6d7d28105d3024bf891d1d2
    gait_p0_70.npz: 79e3ed0b79a5c6779133a7cf59fcab6a46b92e89c40bfe55f0713fbb34cd7cfe
    gait_p0_70_fit.npz: 93d1c96c1c877816359c42fee5cb66fcf7c64d9438aff439b2b3dbe8550bc7a3
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.8
  problem_key: a5b8731067c660b2
  stem: gait_p0_80
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.70 m/s
  cost:
    total: 3785.2019687053676
    torque: 3659.4672087018885
    posture: 125.73476000347908
  solve_time_s: 9.162419266999677
  iterations: 67
  sha256:
    gait_p0_80.yaml: 0445ca4728bb84cab90624af95ff4bc656d1d3ba5652bb5a7aaf4a18323ef3cf
    gait_p0_80.npz: 46f65dc749c068b47daec373ce26f82b6c98274fc41b9c43d498004c7f89141e
    gait_p0_80_fit.npz: a9cf5f72c0d12bdba7e4b589855f1e3efab21d6c71d44b580b0201903d6d5036
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.9
  problem_key: 99d5519309b7e3dd
  stem: gait_p0_90
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 3892.340019294542
    torque: 3764.187052065523
    posture: 128.15296722901917
  solve_time_s: 3.822412856000028
  iterations: 19
  sha256:
    gait_p0_90.yaml: 0e6975a14fc0a093cae18c6965dd277df5b65959bac6a498a6a3ba52cee8619b
    gait_p0_90.npz: 520c9d4357f0bf1865cc32e2132639aaa774ea2e1d815111ec4c3816535d586c
    gait_p0_90_fit.npz: 59eaa767f46863a09d06af83989bd7edec18d4b0860ebade7e8f7fd67e74b5b1
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 1.0
  problem_key: 41136a6c29a6bfe9
  stem: gait_p1_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.90 m/s
  cost:
    total: 4125.4529911234995
    torque: 3962.7138613648417
    posture: 162.73912975865753
  solve_time_s: 3.3575396169999294
  iterations: 23
  sha256:
    gait_p1_00.yaml: bfbf2ce151cbd97a755058540bb42e129717c29fded6ba282592843c59097c6d
    gait_p1_00.npz: 807d172f2f10abdd9883d959ac6fd80fea2149e521beaac1fccfca1a00e5753e
    gait_p1_00_fit.npz: 51e43f2ea9795fb5c3be5b818d11996f0058c2f2703993ec182c70e7a416b161
  fit_config:
    degree: 5
    num_samples: 101
