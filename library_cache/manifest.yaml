format_version: 1
entries:
- speed_mps: -1.0
  problem_key: c1bb3b0f0e07508e
  stem: gait_m1_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.90 m/s
  cost:
    total: 3976.869285614972
    torque: 3861.3181446986696
    posture: 115.55114091630227
  solve_time_s: 14.538947701000325
  iterations: 54
  sha256:
    gait_m1_00.yaml: 3df3c97015bb97f17ba430e135b8f0449fcd24145bbac1351cf1b33c45f3c668
    gait_m1_00.npz: d159b10a5aec37b8076a7d780cd659c48b994bf8734c1c94db0a5668fa4f5852
    gait_m1_00_fit.npz: 0a1df8551c53a655579c0680e48aa364f1861f224d60df0b81080a18ef3348a5
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.9
  problem_key: ed345f722f95e5c5
  stem: gait_m0_90
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 3878.5513763258878
    torque: 3763.653393447559
    posture: 114.89798287832846
  solve_time_s: 8.604777454000214
  iterations: 23
  sha256:
    gait_m0_90.yaml: fbca26e0db48f0e75fe2a300a7fdeb90d5b32cf9eb7717b7ed249eea1b52502d
    gait_m0_90.npz: 6d69e5f34f8b43eeddfced6e1bb81159290e6e8d5872a1104ee48bbda439dedb
    gait_m0_90_fit.npz: a132b4eab3d12629ab65dd93b3406d9f4e6808ef6cdc9c73882641c0f5f86f27
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.8
  problem_key: 8d8285e8c9e484af
  stem: gait_m0_80
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.70 m/s
  cost:
    total: 3790.2813540853685
    torque: 3676.406810709051
    posture: 113.87454337631739
  solve_time_s: 5.536390872000084
  iterations: 20
  sha256:
    gait_m0_80.yaml: 43a73972f0527a8343a94fcb6c730d02bb39a90fee0074275b41c874850fe3cd
    gait_m0_80.npz: e2291d351d35ffca63393f63eef8e8deac77f0581c02fe55dd8c9db6d316410c
    gait_m0_80_fit.npz: b73608c6dd364fe9064d9a32c38e732bc54f1de683347f0e486ca281874e467b
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.7
  problem_key: 5752db4172091160
  stem: gait_m0_70
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 3712.1907426216835
    torque: 3598.7252533134356
    posture: 113.46548930824802
  solve_time_s: 5.359758188999876
  iterations: 19
  sha256:
    gait_m0_70.yaml: 2ab5609ec470c3aaec44ed551458e598a2d0715c0974cf08eafec5780d70abb1
    gait_m0_70.npz: 5f4a52bc965b3c0a83a961df820d0b34de277a5eaf45866dea1df4c8dfcb6ab9
    gait_m0_70_fit.npz: 854d65cd695f24746bf1cecab0d3b8010d99b87b07da73c06a1e8ede40f10074
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.6
  problem_key: 8a7cafb52854c53d
  stem: gait_m0_60
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s
  cost:
    total: 3646.6427348104185
    torque: 3533.469900732857
    posture: 113.17283407756156
  solve_time_s: 5.606138675999773
  iterations: 18
  sha256:
    gait_m0_60.yaml: 18535e1d41f2310e632b9ff7f1aa95443f5694523b63273294cffaacb95c3896
    gait_m0_60.npz: f54349be0b4a439cfd463b872e01e37fc336b1c2cc3c0cb92c0aff00397588e6
    gait_m0_60_fit.npz: daa8071b472f473f29907910d586cd953bf745cacb05e05bb4fc0f9f984374ce
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.5
  problem_key: 53cbd17fef48f196
  stem: gait_m0_50
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 3592.884226284962
    torque: 3480.459708100025
    posture: 112.42451818493679
  solve_time_s: 7.676294662000146
  iterations: 26
  sha256:
    gait_m0_50.yaml: de8d64d58dd5da06cfa251c6586f876073cc53a2dd97c52b3dc9c86413bdcde6
    gait_m0_50.npz: 0ba19484f808f5d1117004b23100701779746ea6e385160ce29c90ec5a44674d
    gait_m0_50_fit.npz: d8ef094562bf27edb310fdda9d296fd5dbdfe55c8322af17de12feec287dcc0f
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.4
  problem_key: ecd4d460567b97b7
  stem: gait_m0_40
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.30 m/s
  cost:
    total: 3550.631999890978
    torque: 3440.4915054880066
    posture: 110.14049440297147
  solve_time_s: 9.546535395999854
  iterations: 30
  sha256:
    gait_m0_40.yaml: a4f669a94e7fe822767515ce603528bc63bcbfaa83cd5591f583242adf94dbd6
    gait_m0_40.npz: 2fb1e289a52c687aa2a47eb94bdfc4dbb1e23ec4051894653c6fd9ad4ff08ace
    gait_m0_40_fit.npz: a4759e402afb0db5265b98466a04ae39b0bd31f9ccc9d95c8f098ed41fc7a155
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.3
  problem_key: 147b90e0f5412850
  stem: gait_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 3527.882235294501
    torque: 3442.4991916068248
    posture: 85.3830436876761
  solve_time_s: 6.359735915999863
  iterations: 19
  sha256:
    gait_m0_30.yaml: 9f90946ae9021c541f0417db6387849307e8373621065f7f301e54001cef7da5
    gait_m0_30.npz: 0ab3d503b99bce1a9e1b74343bd3c94a6c2115a1a0779ff3b811814c72978fe4
    gait_m0_30_fit.npz: 824133ece2b7d3480cea57bd269147067ee42bcecc13cb722a1414c405be007a
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.2
  problem_key: 4f03b35cec6d4956
  stem: gait_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.10 m/s
  cost:
    total: 3523.352262051587
    torque: 3453.3423332841417
    posture: 70.00992876744519
  solve_time_s: 6.221955259999959
  iterations: 22
  sha256:
    gait_m0_20.yaml: 0a0a6c06603c1727360e256156b48eeac475710f2ae27e6a2f1c2b377062c738
    gait_m0_20.npz: 06cf19fc6331a565091ff8ebd2eaae180c617d2cae188261cdd4dd94e6e28719
    gait_m0_20_fit.npz: 69ed5fbdb9df63cfb89d5004024332b32a88bb6aa810464f08d75b437f17974e
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.1
  problem_key: d1373c25d95c3b73
  stem: gait_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3522.121807505078
    torque: 3458.649684279484
    posture: 63.47212322559396
  solve_time_s: 6.712531191999915
  iterations: 24
  sha256:
    gait_m0_10.yaml: 72dac9598f7b431ed2a9da24e0a80e3a1a5aa05a33eb8d252d8e1db27515de15
    gait_m0_10.npz: a576cc9e12016a075caa89b4d8eddd21635b7c6223d73fc0b0a26eb2a03d62c0
    gait_m0_10_fit.npz: 14264522b838365ba5d95672225a70028f25bd9340a4c6120bed0a38139511cd
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.0
  problem_key: 9a53fdd12a0537df
  stem: gait_p0_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: cold
  cost:
    total: 3520.445781919005
    torque: 3458.3248057798555
    posture: 62.120976139149796
  solve_time_s: 31.266866517999915
  iterations: 87
  sha256:
    gait_p0_00.yaml: e9a25e86f0c8c3e8dbc88fae55179d29f4261e73164fd5b7116682979ef0084c
    gait_p0_00.npz: a898d0e36f8f1a61444cdd02474a9038fbc1997436ded6775e2a92f2a5b59a28
    gait_p0_00_fit.npz: e7190a164a5c94f8fe90f9a42693cc14ca3b250c9a8a08e955516a53ad7b3dc1
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.1
  problem_key: 8875a14bb5e12aec
  stem: gait_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3516.887117019019
    torque: 3452.02551787104
    posture: 64.86159914797896
  solve_time_s: 6.455860414999734
  iterations: 23
  sha256:
    gait_p0_10.yaml: fde3fdcb3d3729c5fc0ae9f0659f54839e753b0cf6307dd6144326e9a56bf494
    gait_p0_10.npz: 8bf7c758fa74113e25c86c02a5201cb885989fd5c1a175b9991504b1a4b928ae
    gait_p0_10_fit.npz: 4ff13582fc9c47285ca9f2da417dad5ce9af3e15e0faac2c924acd936aa990bf
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.2
  problem_key: ee9336f837edb82c
  stem: gait_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.10 m/s
  cost:
    total: 3512.018440154948
    torque: 3439.228721114592
    posture: 72.78971904035578
  solve_time_s: 8.535225375999744
  iterations: 27
  sha256:
    gait_p0_20.yaml: ef866bc988f97f973b896236f6e219a045414f4a16369e5aba5d0740ad01ad34
    gait_p0_20.npz: 4db098c16453c4c54be1f749e41d79a0fa2e4feed932ed6d14782dd092ae9936
    gait_p0_20_fit.npz: 24dd2c6893d367ccc0e93d063e75c919deefd396c923795d02393ba8cc965bdc
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.3
  problem_key: c45583dfe975163c
  stem: gait_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 3509.5202970510854
    torque: 3420.1714120978027
    posture: 89.34888495328268
  solve_time_s: 12.33279177400027
  iterations: 39
  sha256:
    gait_p0_30.yaml: 98766eb07c71ab190ea47ed3f1269a80ce445dbec77b7631d7c54be125f0c438
    gait_p0_30.npz: 0b56c8c0642e9ae695e98fc2b651f5bcd8f36fe2497865246ccd077cf98ef0c8
    gait_p0_30_fit.npz: a92655feae335cdc91a826a153bbb1b26785f1d904d6c46e99651ab28bdbba49
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.4
  problem_key: 77501f65a7f29588
  stem: gait_p0_40
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.30 m/s
  cost:
    total: 3525.1000535993558
    torque: 3412.1689634608774
    posture: 112.93109013847852
  solve_time_s: 13.745388426000318
  iterations: 41
  sha256:
    gait_p0_40.yaml: 1bb2660ed08678a4a151202372232c0f7780c9a45fd701f20bcacaaea7e6785e
    gait_p0_40.npz: c2e01352a5859ae5c917d0b4404f57e9156af0bb05b90bf16d6e658e76d3362c
    gait_p0_40_fit.npz: eba387fe81a424063680aa86dd055f96f423f55f42d9d1c9639e23521906c390
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.5
  problem_key: 032c15fdb25403da
  stem: gait_p0_50
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 3558.615245706027
    torque: 3441.4734667667663
    posture: 117.14177893926083
  solve_time_s: 9.149539817999994
  iterations: 32
  sha256:
    gait_p0_50.yaml: d8dc04c2f2e407a268d88190572d648643c630c957d77a4a4d8777fcb7f373e2
    gait_p0_50.npz: bddf78d4d66af85e24cb5a549db477a78796b12b24a465b9d95e33decc1fdf3a
    gait_p0_50_fit.npz: c51ea1f3099a5d7d40296f7e574e4f3b4bdab9addc0570481ab772a430f8ef7b
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.6
  problem_key: 51b89bca24e1282d
  stem: gait_p0_60
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s
  cost:
    total: 3604.6162868903593
    torque: 3485.1357606692873
    posture: 119.48052622107186
  solve_time_s: 10.566915869999775
  iterations: 33
  sha256:
    gait_p0_60.yaml: e3c2f220cf96e206ba804014cda108d748149326db415659b8cf0bfaa0acfae0
    gait_p0_60.npz: 26147d0e5e3bcdd0d93a811b0bcbf8e4d46ce74c5dfc28f737cfb2f34d5811e7
    gait_p0_60_fit.npz: 710a068811a98caae86de555540d37ae71d4c4a2619198f121b0353bd4fb8062
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.7
  problem_key: b28977db05b4b283
  stem: gait_p0_70
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 3663.3128454769912
    torque: 3541.9058957125085
    posture: 121.40694976448282
  solve_time_s: 11.519238785999732
  iterations: 40
  sha256:
    gait_p0_70.yaml: 0b304959a77e64942b06d2936093cc83f4e17c393e3e423d2fc230103cc94c60
    gait_p0_70.npz: 88e99f96c314fd76a74551ca9fa5433d585332e5a82f0a4cb837b0fb25846d54
    gait_p0_70_fit.npz: ef64ec899803ff4d73f6a6e4fa6e2db2a36727ebfcf18bfe9a79c4e6476901d6
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.8
  problem_key: 06a4c4f2319d2617
  stem: gait_p0_80
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.70 m/s
  cost:
    total: 3734.8894346545694
    torque: 3611.4879735462514
    posture: 123.40146110831789
  solve_time_s: 8.270336288999715
  iterations: 22
  sha256:
    gait_p0_80.yaml: 1b57b6d843bf54a25d32a0794ee36ffb6202b9471d67cc21b6e53b4f136a3f5a
    gait_p0_80.npz: a61bad2b71b1d92a1e93501cfde0625a1174a55fc1dd29cca0288a04b8298c1c
    gait_p0_80_fit.npz: 4f79753d6a917ad2b68fa543953de781a269a916570503d298086feae6f4b751
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.9
  problem_key: bdab22fac1af48d4
  stem: gait_p0_90
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 3816.9039682301423
    torque: 3691.708658087067
    posture: 125.19531014307557
  solve_time_s: 6.683421158999408
  iterations: 22
  sha256:
    gait_p0_90.yaml: 1b032adb1fb283ea2b165d5ccac655b0ce95377485e6f57645a08655dc645b49
    gait_p0_90.npz: d02863baf3298b25e27ae16d9023a1bf3cf0acba54966c3248c5200e02631d92
    gait_p0_90_fit.npz: 10c043eba6e077a4e7d66066991d875a3522912331c8b4eff67447fe1d648d9f
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 1.0
  problem_key: 055f62a5323b1ebd
  stem: gait_p1_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.90 m/s
  cost:
    total: 3970.1250017580946
    torque: 3836.778441260922
    posture: 133.34656049717236
  solve_time_s: 6.186418602000231
  iterations: 23
  sha256:
    gait_p1_00.yaml: 20448d59cdcf698a9fc58d58dc36b12fc11c0340737303683cb0242b5492cb6c
    gait_p1_00.npz: 1c5bbf39cecf226cf262f6bef3e4f5466f9aab26320b9e40b98327d2abf0d36e
    gait_p1_00_fit.npz: 3192d12f4686b23bc23d1a785f10e7a691f1ee5890e9d4a8120b129315c9da9b
  fit_config:
    degree: 5
    num_samples: 101
