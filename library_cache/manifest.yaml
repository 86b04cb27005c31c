format_version: 2
entries:
- speed_mps: -1.0
  problem_key: ad442ba666d10867
  stem: gait_m1_00_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4620.485858849705
    torque: 4432.623243436099
    posture: 187.86261541360602
  solve_time_s: 9.345850502999383
  iterations: 18
  sha256:
    gait_m1_00_vy_m0_30_h_m0_10.yaml: 3abe9ffbbbd1064c3ae85694cbe698a5940c3c8245f4576005704b82ef1aebe6
    gait_m1_00_vy_m0_30_h_m0_10.npz: 284d93594783ae4da562b2150147fb5b7e5249342667c2802432f29fd692b888
    gait_m1_00_vy_m0_30_h_m0_10_fit.npz: 9bed497a3b6cab96aaa02ea3b5f5d5619a1dc1ac87d195dd7b413696f7b30339
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:29666
- speed_mps: -0.8
  problem_key: bc259eee32cf019f
  stem: gait_m0_80_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4483.531795424351
    torque: 4300.029623702461
    posture: 183.5021717218899
  solve_time_s: 21.0246702450022
  iterations: 39
  sha256:
    gait_m0_80_vy_m0_30_h_m0_10.yaml: c816f1c36a2f3f501b3cd70c615f9df40f38b92fb086ddcab055d38061881b9d
    gait_m0_80_vy_m0_30_h_m0_10.npz: 7577f57ad6770d48441548f1eee83b0f42feb826969dc056e5ce5f378e7e01b2
    gait_m0_80_vy_m0_30_h_m0_10_fit.npz: b31261905bebc2ddefce0ced73061c569004975e176aff686e310ffe59eba158
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:29666
- speed_mps: -0.6
  problem_key: fe4f3a49cf4bc6fe
  stem: gait_m0_60_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4400.608395156435
    torque: 4228.7879861782385
    posture: 171.82040897819707
  solve_time_s: 14.686293400001887
  iterations: 26
  sha256:
    gait_m0_60_vy_m0_30_h_m0_10.yaml: 12d26e7a05fc46415e1c8bd00a882deac53b4a392753f7f33c75931ecace796f
    gait_m0_60_vy_m0_30_h_m0_10.npz: 38da33867a0594cf76e6cd06b8b3deebbaf29d83bd565991d672ba36231ec02d
    gait_m0_60_vy_m0_30_h_m0_10_fit.npz: 480342633b6645d62a078bc3f6a1d7460b864bfd2e96c59c7a4bbe67849963d7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:29666
- speed_mps: -0.5
  problem_key: 3280a710f9783772
  stem: gait_m0_50_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s, h -0.05 m; pair re-solved
  cost:
    total: 4382.562445084799
    torque: 4226.043978291515
    posture: 156.51846679328497
  solve_time_s: 3.7194719160033856
  iterations: 12
  sha256:
    gait_m0_50_vy_m0_30_h_m0_10.yaml: c89b4cc33c19440c49a3e0a056ff992a2d43bb1d59b7d6c8b3b8582cf1785972
    gait_m0_50_vy_m0_30_h_m0_10.npz: ba4586e4766e5bca6f2386af04de6e99efeb80c35e0224a9bd47b7e95998dcdd
    gait_m0_50_vy_m0_30_h_m0_10_fit.npz: c6038e5fa79637d6fa06330fe977725f08beef5dcb107b31d0bfc8bba049e5f3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:9949
- speed_mps: -0.4
  problem_key: cf79c9c43f3ec6a9
  stem: gait_m0_40_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4429.507863478371
    torque: 4316.916264233196
    posture: 112.59159924517664
  solve_time_s: 9.547734637002577
  iterations: 16
  sha256:
    gait_m0_40_vy_m0_30_h_m0_10.yaml: 894fca5d72f8d4101510574d33e47eda5f5ffd5a22a1064be300cdd8f6c5df60
    gait_m0_40_vy_m0_30_h_m0_10.npz: 8c39cee71c8875a507ad84d1598732ce260fb08a58b6b01ef3e2a05ad1343d20
    gait_m0_40_vy_m0_30_h_m0_10_fit.npz: 10dfdae8326fe34d62d6d60e0f7fe1148c6bb35e617e3f607d2d808ce3e48cde
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: -0.2
  problem_key: 80e286115ee7ff5a
  stem: gait_m0_20_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4538.965524135343
    torque: 4423.7446699369975
    posture: 115.22085419834491
  solve_time_s: 7.082360162996338
  iterations: 9
  sha256:
    gait_m0_20_vy_m0_30_h_m0_10.yaml: 5570560af2785aca19f85a19fbe412cc7dc6641a94add5ff9301891977232b0c
    gait_m0_20_vy_m0_30_h_m0_10.npz: e3551ae25823bdbd17bc8b6c52b742a443a0a863616d7f16774945061aee837e
    gait_m0_20_vy_m0_30_h_m0_10_fit.npz: fd0db43f00d0ea110344b711604f679e68f24ed3d3f2c57b5847f4334eb8723e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.0
  problem_key: b3ba89ac3c61408b
  stem: gait_p0_00_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4594.238751538578
    torque: 4472.837640268148
    posture: 121.40111127043056
  solve_time_s: 6.421293528001115
  iterations: 11
  sha256:
    gait_p0_00_vy_m0_30_h_m0_10.yaml: 2a4aac59748b8e6d2f24e637bc97db3becb302e2e1e6a31b80fc9b26ffae3d0a
    gait_p0_00_vy_m0_30_h_m0_10.npz: 1ba0122482a74560ffe88dd369bf68d6158006407bd47df927bec98cf623418c
    gait_p0_00_vy_m0_30_h_m0_10_fit.npz: 132b5c7edcd73f4159f8d4ff5d68a2dae1e20b83a340a91d0209e68ef37e3205
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.2
  problem_key: 5bc73568797dc24e
  stem: gait_p0_20_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4594.29029645002
    torque: 4478.98725695193
    posture: 115.30303949808983
  solve_time_s: 7.395999578999181
  iterations: 14
  sha256:
    gait_p0_20_vy_m0_30_h_m0_10.yaml: 8bb84eadd98ec6c7e3010677b78e07d60580b0807b0ff4f3d3e08b525052089a
    gait_p0_20_vy_m0_30_h_m0_10.npz: 20e113b5145f1df2e1071423fe25af7467b68523cfb67a0e0f5777fe1ae9bd0c
    gait_p0_20_vy_m0_30_h_m0_10_fit.npz: 63b55b344bb309e4b36f57aba2d78197122f8d6f4db1f7566b54a8e2eaee0098
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.4
  problem_key: 30a8702ea0e0bcfc
  stem: gait_p0_40_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4539.402296053737
    torque: 4427.658775423626
    posture: 111.7435206301096
  solve_time_s: 13.720150768000167
  iterations: 18
  sha256:
    gait_p0_40_vy_m0_30_h_m0_10.yaml: c0269f6e749b8fe65e06084048ace2711d2acfd119331c68851ef40c31483c2e
    gait_p0_40_vy_m0_30_h_m0_10.npz: 40b776de2f6fc64648f84c515a5ceba470087ceac59ff8c96361f61909ac6abb
    gait_p0_40_vy_m0_30_h_m0_10_fit.npz: f5aa4b695f111cc5a242c3fef0b9f6c40597bef851a3f7d1973a5d6f522b7d58
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.5
  problem_key: 36e744a5effc70a1
  stem: gait_p0_50_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of +0.50 m/s, vy +0.30 m/s, h -0.10 m (was warm from
    +0.50 m/s, vy -0.30 m/s, h -0.05 m)
  cost:
    total: 4516.449301428353
    torque: 4360.98610692522
    posture: 155.46319450313194
  solve_time_s: 3.148562596004922
  iterations: 12
  sha256:
    gait_p0_50_vy_m0_30_h_m0_10.yaml: 8d41c43ed8286b03252441ec8afd3a00a2ea66f0c06b904b0e255cfd6999cc85
    gait_p0_50_vy_m0_30_h_m0_10.npz: 3de01003d70b5b9f2beae81b0b1592c24796564b432fb969620577109e0837ce
    gait_p0_50_vy_m0_30_h_m0_10_fit.npz: 2212ae51fa8d960cef06060bc56a462de7f68c9539df67471e609aed8d136148
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:9949
- speed_mps: 0.6
  problem_key: a8006afdd745d5dd
  stem: gait_p0_60_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4562.426726806178
    torque: 4392.524251878316
    posture: 169.90247492786133
  solve_time_s: 8.776757582003484
  iterations: 13
  sha256:
    gait_p0_60_vy_m0_30_h_m0_10.yaml: 96c44560b4e2fbf960b42dd9fda7dac466060783293c7dddab33278e9d874d94
    gait_p0_60_vy_m0_30_h_m0_10.npz: ee75e5f0c2dee0904c4e11969a928a4bd3f0408a4322fb9fd713737d2f1b504f
    gait_p0_60_vy_m0_30_h_m0_10_fit.npz: 238ceb42d4cc2031cb01779881086cbb63aba8f7ccde02aaaa8bd9222585b403
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.8
  problem_key: d5cb67bd607b6945
  stem: gait_p0_80_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4693.274160527512
    torque: 4516.592567721179
    posture: 176.6815928063334
  solve_time_s: 18.9635769000015
  iterations: 17
  sha256:
    gait_p0_80_vy_m0_30_h_m0_10.yaml: 7a9310b03c3d0cba97e93e1dd0a2d7261eb9b110108f0ccb6b36099af2fa631b
    gait_p0_80_vy_m0_30_h_m0_10.npz: c5605300a8c2bef07572175dec5be286b3d9cdee7cf2d5cdba342a9c8d757aa7
    gait_p0_80_vy_m0_30_h_m0_10_fit.npz: 4458f24a30e01753750face015d78c92037ff13b5a694b20af7a57d5eaf2e1e0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 1.0
  problem_key: 3616ab9d4ed1ebba
  stem: gait_p1_00_vy_m0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.20 m/s, h -0.10 m
  cost:
    total: 4858.751550178898
    torque: 4679.047650307248
    posture: 179.70389987164953
  solve_time_s: 7.635891786994762
  iterations: 14
  sha256:
    gait_p1_00_vy_m0_30_h_m0_10.yaml: 085695ff8dabe677c4f34129c09e4531a638963690a8621065ae7fba8cc72bab
    gait_p1_00_vy_m0_30_h_m0_10.npz: ff93f8ba656e207528bd0bedd6d3f8e95b7da4d43f03caef1b1bd899ccc69739
    gait_p1_00_vy_m0_30_h_m0_10_fit.npz: 4aceae08dbeeec5a86022daf2321e36354d25a92f549a957d8db49e80c739966
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.3
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: -1.0
  problem_key: 50a962172da0cb2e
  stem: gait_m1_00_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4356.458731409356
    torque: 4178.251088852796
    posture: 178.2076425565598
  solve_time_s: 23.06206973100052
  iterations: 26
  sha256:
    gait_m1_00_vy_m0_30_h_m0_05.yaml: b5f29d21c4f908abbc4f2e9161a4ad346e9f3607bcb731c7001fa854d77db646
    gait_m1_00_vy_m0_30_h_m0_05.npz: c6a5cbb9bb571651b68071b3ee154c4b626c77ed706d41d311daa865ff80dd86
    gait_m1_00_vy_m0_30_h_m0_05_fit.npz: d0ddb3eaad9ec0b13a2fb8e33dd350141748d0cfb7fce0a9bc2690a1617e0f65
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:29666
- speed_mps: -0.8
  problem_key: 9b6bd4d102f60757
  stem: gait_m0_80_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4214.6872781129305
    torque: 4040.2753879635643
    posture: 174.41189014936631
  solve_time_s: 16.17454040899611
  iterations: 18
  sha256:
    gait_m0_80_vy_m0_30_h_m0_05.yaml: 0af40fc3b0950e0e0e44b09ac39cf54fb2a12044558c335b42bc169139d38b1c
    gait_m0_80_vy_m0_30_h_m0_05.npz: 066e01d019807a8d618df5a11390c509fa86fd8564fd50ed67c72550d258373b
    gait_m0_80_vy_m0_30_h_m0_05_fit.npz: 11df69978ec2b2ed0329274b565ffc64513efff96f7e41e8c5ec0f27cae99923
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:29666
- speed_mps: -0.6
  problem_key: da0db1c377e955f7
  stem: gait_m0_60_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of -0.60 m/s, vy +0.30 m/s, h -0.05 m (was warm from
    -0.60 m/s, vy -0.20 m/s, h -0.05 m)
  cost:
    total: 4125.905992201249
    torque: 3960.955415951595
    posture: 164.9505762496544
  solve_time_s: 21.31714468500286
  iterations: 17
  sha256:
    gait_m0_60_vy_m0_30_h_m0_05.yaml: ed6b028bee5ac7184c1d8ae3b710ae9165e11d39e5c916cff63fe2b3ab43c248
    gait_m0_60_vy_m0_30_h_m0_05.npz: 7d309d7a976a5e4fe9c4cc5e0a71cbc296daf2592050b55c161fc6481492c93a
    gait_m0_60_vy_m0_30_h_m0_05_fit.npz: d6e300e044bb2aa44e0bd2c6a34d2dd23c887f4df4810649559c64e2a393b798
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:9492
- speed_mps: -0.5
  problem_key: 82fa0099cbbee117
  stem: gait_m0_50_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s; pair re-solved
  cost:
    total: 4104.737974480958
    torque: 3954.1333977109607
    posture: 150.60457676999684
  solve_time_s: 2.9788283800007775
  iterations: 12
  sha256:
    gait_m0_50_vy_m0_30_h_m0_05.yaml: 34eb6bb278624fcfc3a1b0054be725513dd53a4c32c41f12857c94418db0fc4a
    gait_m0_50_vy_m0_30_h_m0_05.npz: c4a156b5a96946e3eb2ccd32b9add88a7d2d38e332864a2aacbc5f727781f82a
    gait_m0_50_vy_m0_30_h_m0_05_fit.npz: a82b261353fa96afe47df47a1157f6c940009eb16beb5e5fc3490af0f51898bd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:9949
- speed_mps: -0.4
  problem_key: 2c75697d6aa06e1b
  stem: gait_m0_40_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4149.003123198207
    torque: 4042.5419455357114
    posture: 106.46117766249522
  solve_time_s: 11.461723023996456
  iterations: 15
  sha256:
    gait_m0_40_vy_m0_30_h_m0_05.yaml: 98dfe954a2eadc4110e28cb729ab8724169aa4b898195a1f6e6ecdc212ab6da0
    gait_m0_40_vy_m0_30_h_m0_05.npz: 3d6c5d0aee554166d8c0a5824ff0ba740a09084b3ca47d1f97439459b5059e53
    gait_m0_40_vy_m0_30_h_m0_05_fit.npz: 302c173ebb8ed66db82dc141f3c07e88d2ddfa516d573108240af86ca95144da
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: -0.2
  problem_key: 49bffe26797b6051
  stem: gait_m0_20_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4250.898638467022
    torque: 4141.767925624216
    posture: 109.13071284280534
  solve_time_s: 5.142438884999137
  iterations: 9
  sha256:
    gait_m0_20_vy_m0_30_h_m0_05.yaml: 32d3ae2306d6b09f1209307525f02f71fa5eabb9348b25fee62a12ea25ddc017
    gait_m0_20_vy_m0_30_h_m0_05.npz: b5b34b6e351dc01702ad092fac137d5ad12b863d782e4cbb988b6bd735d405ac
    gait_m0_20_vy_m0_30_h_m0_05_fit.npz: 40ac218e4d54e052c3f33932460670bd53699b7440e90dd0b6af523eba97f989
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.0
  problem_key: 96643f6c5e17f4ca
  stem: gait_p0_00_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4300.668456830872
    torque: 4185.078989042217
    posture: 115.58946778865487
  solve_time_s: 2.869899607998377
  iterations: 9
  sha256:
    gait_p0_00_vy_m0_30_h_m0_05.yaml: fed0291ed8333bd9d8de56393e2756f212dddcf1d8da80d1bb508d187838c000
    gait_p0_00_vy_m0_30_h_m0_05.npz: bd1d56ca5fb8574b63c49d928f019aef1bd205a6b1afdf2f07eb109bf43d4588
    gait_p0_00_vy_m0_30_h_m0_05_fit.npz: c76556b35965ad892125b2aec869144d098db4f2e446c5aa0ff77b43191c52ea
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.2
  problem_key: 670da02a8b73e5c8
  stem: gait_p0_20_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4297.420532004175
    torque: 4187.019882977049
    posture: 110.40064902712633
  solve_time_s: 11.109261801000684
  iterations: 13
  sha256:
    gait_p0_20_vy_m0_30_h_m0_05.yaml: 6b04c2c9fd39688167d29db889e2d1d7e12203ee86aca86451906a3ec1541180
    gait_p0_20_vy_m0_30_h_m0_05.npz: fc8f06cd4d5a32a9327b7e48e0d8c1928eb1f0e13b4a9b1254bbaf5e1e8ca32e
    gait_p0_20_vy_m0_30_h_m0_05_fit.npz: 6c76cac5d9d2cc0f0f55d7c75800b38e026898a7a492409d0f0432cf6197f40e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.4
  problem_key: 73e2ef65e22b236f
  stem: gait_p0_40_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4240.649513561655
    torque: 4132.490081642833
    posture: 108.15943191882266
  solve_time_s: 10.570258491999994
  iterations: 19
  sha256:
    gait_p0_40_vy_m0_30_h_m0_05.yaml: 67be225fda26f61d84f128bd30c84b27b0079feb60ab2a264f22ab6563b5ef23
    gait_p0_40_vy_m0_30_h_m0_05.npz: f0be6b0843336032fa5950c2ff3d72b2e8e5f746b9e6e05e53dfdeeaad4a27b1
    gait_p0_40_vy_m0_30_h_m0_05_fit.npz: d7b2f3dde4e2dc93cefcb91bc1c4cd15eb85d03e080ac536250209e855e45f1f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.5
  problem_key: a82b44a63097bf8f
  stem: gait_p0_50_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of +0.50 m/s, vy +0.30 m/s, h -0.05 m (was warm from
    +0.50 m/s, vy -0.30 m/s)
  cost:
    total: 4216.6225897811055
    torque: 4064.4497852997397
    posture: 152.1728044813663
  solve_time_s: 4.185357615002431
  iterations: 11
  sha256:
    gait_p0_50_vy_m0_30_h_m0_05.yaml: 502c70bcdebfeb578addbad4edebf4596855d718b630ee65abc3f820c4f0b458
    gait_p0_50_vy_m0_30_h_m0_05.npz: b286ffcc5618fe1ff9a0b4ce53d754c24acbb1afc6eca390ee825766014d92c8
    gait_p0_50_vy_m0_30_h_m0_05_fit.npz: dfcbcb0962a4fc10d157d1ffaae6cb29ff4764638dd58b4594118c21a394bcf1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:9949
- speed_mps: 0.6
  problem_key: 793bdf3279a24f14
  stem: gait_p0_60_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4260.636591071207
    torque: 4094.108525840796
    posture: 166.52806523041068
  solve_time_s: 8.082984458000283
  iterations: 11
  sha256:
    gait_p0_60_vy_m0_30_h_m0_05.yaml: 847a8dc14859b004dd00b62f0c71c599c83022ed0c6106be6b7ece598a123834
    gait_p0_60_vy_m0_30_h_m0_05.npz: a805cf72e04c96269c7fa0bfbebf4bb034d66b14047e1b7c63bef73c7bfbbbb9
    gait_p0_60_vy_m0_30_h_m0_05_fit.npz: b77d78abd41192e949c5f69f44c918362251875a89a526e8674afa02e496a6fb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.8
  problem_key: aafcda07eba08b2e
  stem: gait_p0_80_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4388.815944657741
    torque: 4215.092413135325
    posture: 173.72353152241607
  solve_time_s: 7.039114475999668
  iterations: 13
  sha256:
    gait_p0_80_vy_m0_30_h_m0_05.yaml: 191115014bfa7e0c657c9fdf70e4dacfa4879d0f7343fcaddf139cadb8883f6f
    gait_p0_80_vy_m0_30_h_m0_05.npz: a86612fe94fc9e328e7dcc951a7018725927d5134cf92d251d848347d69938cf
    gait_p0_80_vy_m0_30_h_m0_05_fit.npz: c6604e7a3e319599cc8648577d3c39d2e5edd0972bbf4e1e2d11a8fd62773503
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 1.0
  problem_key: 7d2122e2ff627e77
  stem: gait_p1_00_vy_m0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.20 m/s, h -0.05 m
  cost:
    total: 4552.893295642438
    torque: 4375.654570676523
    posture: 177.23872496591554
  solve_time_s: 10.177955635997932
  iterations: 12
  sha256:
    gait_p1_00_vy_m0_30_h_m0_05.yaml: 4dcf9141e6ff1481c66c7729a20b06002b93a454c872a03e40f61477624f0b4d
    gait_p1_00_vy_m0_30_h_m0_05.npz: f9826a0aadae7cc707abf6dc65fc7d1f030a47d7ea8ac1ee9cd55b4e7db9fbad
    gait_p1_00_vy_m0_30_h_m0_05_fit.npz: 5d6173431e371544a145a7564bae6ba06cd6e42e76f0f64bb75ce7ff6aad04a0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.3
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: -1.0
  problem_key: 23b6b39c1cf1ae94
  stem: gait_m1_00_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.20 m/s
  cost:
    total: 4121.668197094669
    torque: 3951.8387422416126
    posture: 169.82945485305595
  solve_time_s: 9.468200725998031
  iterations: 19
  sha256:
    gait_m1_00_vy_m0_30.yaml: 7e231cbbdccdbfd3b2d6c1e1dd7c48a94e3606cccc50be2301d70ef00715b29f
    gait_m1_00_vy_m0_30.npz: f03b2f5bda4e0094a35b5e3bc58a182ab5db0617c4b8359fa4f52c83cd27c086
    gait_m1_00_vy_m0_30_fit.npz: 11bdea66b40ebc09fd15e9a4176b17c5f2830becdd99350c35e0abeac7713bc5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:29666
- speed_mps: -0.8
  problem_key: 825d5bb34f40eba0
  stem: gait_m0_80_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.20 m/s
  cost:
    total: 3962.184671791353
    torque: 3794.331569876083
    posture: 167.85310191526983
  solve_time_s: 20.86277724699903
  iterations: 16
  sha256:
    gait_m0_80_vy_m0_30.yaml: 03baedbbf63ded129af282fceb79449c57041dfe6491f78f90f31ba318b4a818
    gait_m0_80_vy_m0_30.npz: ed1cf7e4bad94c51a8f8e1c613e4497c15a4caf7ba9af719880727204062f768
    gait_m0_80_vy_m0_30_fit.npz: c14ed0ae1cf2f833b6d2a79481be281743356c29720e77a61567e98f7c88a382
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:29666
- speed_mps: -0.6
  problem_key: e7a4ec8ff385c016
  stem: gait_m0_60_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.20 m/s
  cost:
    total: 3854.44940039642
    torque: 3693.9148230025776
    posture: 160.53457739384248
  solve_time_s: 9.393356543005211
  iterations: 14
  sha256:
    gait_m0_60_vy_m0_30.yaml: 27b40c6dda03664009f50790d6d030a8e56c30d6ae55b2a8b899e367618ba95e
    gait_m0_60_vy_m0_30.npz: 53916236a94911308ea5ca1d98135867be5eb35ed4a8614317e24dab2dd9d8b9
    gait_m0_60_vy_m0_30_fit.npz: 7fa870f064f634cb1147ecddee849d88fa98559c47aa129ab871a78c03b004ea
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: -0.5
  problem_key: 1947b05ca705d9ae
  stem: gait_m0_50_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of -0.50 m/s, vy +0.30 m/s (was warm from -0.40 m/s,
    vy -0.30 m/s)
  cost:
    total: 3824.0650029683475
    torque: 3676.914562152597
    posture: 147.15044081575053
  solve_time_s: 3.9444936780055286
  iterations: 15
  sha256:
    gait_m0_50_vy_m0_30.yaml: a92e3dfe67a1f0140a773ade9bf5b42a455000e32bd7b734cffc38ee8ffae59d
    gait_m0_50_vy_m0_30.npz: 70450c81864e6f90bcbbca4f770a2b0899feb8bf337bc2590d192bdabed8b8d7
    gait_m0_50_vy_m0_30_fit.npz: 824df010d3eeef228ecf438e39c8be3f461ad215ad41fcfba513c8cef09841a9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:9949
- speed_mps: -0.4
  problem_key: 45585d53cd0a8f58
  stem: gait_m0_40_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.20 m/s; pair re-solved
  cost:
    total: 3864.7671301661926
    torque: 3765.8688735120677
    posture: 98.89825665412528
  solve_time_s: 10.214797706001264
  iterations: 12
  sha256:
    gait_m0_40_vy_m0_30.yaml: fb9137984362c5cb3c1956fd48397532be8b5f6d5778f76fdcb7feae6f68f3d1
    gait_m0_40_vy_m0_30.npz: 6bf5f3ad8c5f0bc629c74b1b1f92b8e793b6e8791408c087a1d9af7bf61679f8
    gait_m0_40_vy_m0_30_fit.npz: 49361260b46e01de38c937144deb1d84249de403581bef399589ed92e591d81e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:9489
- speed_mps: -0.2
  problem_key: 0671ae8607c8757e
  stem: gait_m0_20_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.20 m/s
  cost:
    total: 3959.3082810588458
    torque: 3859.9891568705225
    posture: 99.31912418832331
  solve_time_s: 5.901028052001493
  iterations: 12
  sha256:
    gait_m0_20_vy_m0_30.yaml: 69b25ba83b8761bc61331645edded106216d1b0014e0eef2da26f94906577787
    gait_m0_20_vy_m0_30.npz: 3aa6b10574b77bd1167350c334a4c0b8ceb052bc09879f7d0a95d84a454ff634
    gait_m0_20_vy_m0_30_fit.npz: 896cbc0ab80e0a92c279e6cb1d10518524ad6856e4e174fc2cf87ca774f47262
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.0
  problem_key: cf00387a68eba7ff
  stem: gait_p0_00_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.20 m/s
  cost:
    total: 4003.4905140641868
    torque: 3898.346258655738
    posture: 105.14425540844849
  solve_time_s: 5.745398075996491
  iterations: 11
  sha256:
    gait_p0_00_vy_m0_30.yaml: ac897fde03d7b33a7b0a0ed61471b6323383a60a7ba9e9ea4c5ce2d53114756a
    gait_p0_00_vy_m0_30.npz: b986ba1b798ad10e78ed09c72f0aa43fcc6087eee015344cd28ddc5008de7c46
    gait_p0_00_vy_m0_30_fit.npz: cedfd888a4ea81d31d46f1b46793f85a3eae6dda01e9a06e8a568914658ef229
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.2
  problem_key: d26f1e45bee45dc1
  stem: gait_p0_20_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.20 m/s
  cost:
    total: 3992.5656132201343
    torque: 3892.3419813699616
    posture: 100.22363185017278
  solve_time_s: 2.897555404000741
  iterations: 11
  sha256:
    gait_p0_20_vy_m0_30.yaml: ad5418598b4f2b116ee2837c2c60ace40927823bd4851391242f89622a72cc9e
    gait_p0_20_vy_m0_30.npz: db854ced80ee3120ef353528f6502f128bc40bac3fc68ff073f373af0c78aee3
    gait_p0_20_vy_m0_30_fit.npz: 75e02b5b4b478d643ab8f9c57cc82f2bc833dc8cdeea7a7e8a948b662a19d365
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.4
  problem_key: e434a2a377511f24
  stem: gait_p0_40_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.20 m/s
  cost:
    total: 3928.4708835706706
    torque: 3829.5319578710723
    posture: 98.93892569959827
  solve_time_s: 14.10233673699986
  iterations: 12
  sha256:
    gait_p0_40_vy_m0_30.yaml: 4e335f11090e7544e6e8f6ebff9ed8161ba6e18b82296e427347cedb3f3a365b
    gait_p0_40_vy_m0_30.npz: f197d342fff33dbab5eafd28242dce287ad8570ee1545d7348642843693840d0
    gait_p0_40_vy_m0_30_fit.npz: 675a0cea4e4f1e69fb832b998eb43f954912cf4488939c71fd39539b97acbe3d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.5
  problem_key: 3e86375893e310c1
  stem: gait_p0_50_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of +0.50 m/s, vy +0.30 m/s (was warm from +0.40 m/s,
    vy -0.30 m/s)
  cost:
    total: 3904.3713525398953
    torque: 3761.722655007593
    posture: 142.64869753230215
  solve_time_s: 3.9420266109955264
  iterations: 14
  sha256:
    gait_p0_50_vy_m0_30.yaml: 04c68651f6f9bf9d09dd0d91402c7e0b398c1be207847d6be4e591696fafd26e
    gait_p0_50_vy_m0_30.npz: a664b6124c2e26631a6976c424952f62f159fb1abf0a17b3cb8e7cd017c47339
    gait_p0_50_vy_m0_30_fit.npz: d792cac895b079cecad5f11faacd55547da0932fa579e3dd0bdc8adb78f585cd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:9949
- speed_mps: 0.6
  problem_key: 432c5acfe62e73e8
  stem: gait_p0_60_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.20 m/s
  cost:
    total: 3950.46306162321
    torque: 3790.4941495112794
    posture: 159.9689121119307
  solve_time_s: 11.936495615998865
  iterations: 15
  sha256:
    gait_p0_60_vy_m0_30.yaml: 672a74fb9a69cfa5ae217752b9c6da08b942a8a1ee5019c7f45e3dd634d67532
    gait_p0_60_vy_m0_30.npz: e563d670d2c72ea41f4f3aceef1df4445697c28370502fd4ff0cedf676fa043a
    gait_p0_60_vy_m0_30_fit.npz: 2cb9a01942a70eb07c5fa24fc1a5c8ec0e1e4806f5857511df1cd5b951786602
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.8
  problem_key: ecf65939c97cd819
  stem: gait_p0_80_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.20 m/s
  cost:
    total: 4091.308010695515
    torque: 3923.0500196058224
    posture: 168.25799108969255
  solve_time_s: 11.740514441000414
  iterations: 15
  sha256:
    gait_p0_80_vy_m0_30.yaml: 8d7f1f458e40a34ab2fd0786c170fcdd1e31ae1dc80d3af1d42286d22a91e281
    gait_p0_80_vy_m0_30.npz: 6a4e337fa25eb3124857bbb04e023da79a880afa1c08ff28a8fba23bf93d5b84
    gait_p0_80_vy_m0_30_fit.npz: cb3bc239f2906b14f35a3828f4bfdc336fbcd99382f770e9f57a5a55b77056f6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 1.0
  problem_key: e9bbe4fbbf1e0ba0
  stem: gait_p1_00_vy_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.20 m/s
  cost:
    total: 4276.81301704121
    torque: 4102.542040002193
    posture: 174.27097703901597
  solve_time_s: 6.416670685001009
  iterations: 12
  sha256:
    gait_p1_00_vy_m0_30.yaml: 023b0a2bb549593d5fa9a316696624f2a1029e1a71bbf2caa7713886964199b4
    gait_p1_00_vy_m0_30.npz: bb1108c43ee4c4b67d457922be0956ffd8164783a2bbe80e8f97d1f3737bdddd
    gait_p1_00_vy_m0_30_fit.npz: 40757bbe5f78d7e0344914f3aec3b2558af39e2b201e9f9299549883648da3dc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.3
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: -1.0
  problem_key: 7bb64bf18210cd27
  stem: gait_m1_00_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4563.6067638209115
    torque: 4392.97770519724
    posture: 170.62905862367307
  solve_time_s: 19.165286837000167
  iterations: 26
  sha256:
    gait_m1_00_vy_m0_30_h_p0_05.yaml: 7839adb55f9ff09f40d6748961eba5027955cd206e34848912cd1499af09465a
    gait_m1_00_vy_m0_30_h_p0_05.npz: 52afc5264219cc2e03394f264b6562acd7a5588efedebfed1e514e760ded5b22
    gait_m1_00_vy_m0_30_h_p0_05_fit.npz: 98a4957af825d8a738d6e8ed92cd08b64fbb920526243038168ea95e32d1fe28
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: -0.8
  problem_key: a767741cd036eb0e
  stem: gait_m0_80_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4410.222842675831
    torque: 4241.03569529092
    posture: 169.18714738491116
  solve_time_s: 17.554896750996704
  iterations: 15
  sha256:
    gait_m0_80_vy_m0_30_h_p0_05.yaml: 0be0555855053640e6506b1c3b7c6e8da7dce189b5d942e93ebb62e66e332c94
    gait_m0_80_vy_m0_30_h_p0_05.npz: b91f59f45ad46b76a3c64cfb0454280823af519f8bbafacb1bd2d7cb7f872e5d
    gait_m0_80_vy_m0_30_h_p0_05_fit.npz: cc2066ad6cc326cd53d68a14a9bceba6c81c065c43ca34f5970a21f00e307fe8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: -0.6
  problem_key: 4e9e7c6c33643360
  stem: gait_m0_60_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4306.9451891608205
    torque: 4144.751903822471
    posture: 162.19328533834926
  solve_time_s: 36.70599767599924
  iterations: 29
  sha256:
    gait_m0_60_vy_m0_30_h_p0_05.yaml: 9a05662a85c2f68697efcd368c694a4fd07005683a137567d642ed78cdf63773
    gait_m0_60_vy_m0_30_h_p0_05.npz: 6e3ef706f2182410678fa406bbb04f6bb47edd8070d1f63269c38bb534c7c47d
    gait_m0_60_vy_m0_30_h_p0_05_fit.npz: 9fa09fef3cf91a1075b78d5aa63c053c3a6bd3e4dc2e48429e0bf9a05064b988
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: -0.5
  problem_key: 366d3e682f6ec1e3
  stem: gait_m0_50_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s; pair re-solved
  cost:
    total: 4277.9417598280215
    torque: 4130.452539922617
    posture: 147.4892199054044
  solve_time_s: 2.9077042610006174
  iterations: 11
  sha256:
    gait_m0_50_vy_m0_30_h_p0_05.yaml: e69634fa1ba70c4556cf86e340a9bbb51bbff9aff0d35dd7915c086768892463
    gait_m0_50_vy_m0_30_h_p0_05.npz: 14f81d2971519524c9dd913931a0086e897795505ffa083546c0fdff9c161e99
    gait_m0_50_vy_m0_30_h_p0_05_fit.npz: 934bccac6848166cbbe59d66b01467ff5411583207e45c56111395dbdbe489cc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:9949
- speed_mps: -0.4
  problem_key: 3eca3cfaf456b5c1
  stem: gait_m0_40_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4308.487096510971
    torque: 4201.548479750322
    posture: 106.93861676064853
  solve_time_s: 7.464215865002188
  iterations: 13
  sha256:
    gait_m0_40_vy_m0_30_h_p0_05.yaml: 59ebcb50f815193d8fde68d071dfa9a05ffb5a54354b30907a3413a4dab12184
    gait_m0_40_vy_m0_30_h_p0_05.npz: 963eea9edf2b36f44a48d470a6dd630e935f5ef320976fd920f26c348c8f492f
    gait_m0_40_vy_m0_30_h_p0_05_fit.npz: 71960c5634f3a986e770d8c4ae6ee11121021d17fc47ec81e2b0a9531a00eb6b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: -0.2
  problem_key: 6f8191152719af00
  stem: gait_m0_20_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4393.35083130304
    torque: 4284.62118724084
    posture: 108.72964406219957
  solve_time_s: 5.621319737998419
  iterations: 10
  sha256:
    gait_m0_20_vy_m0_30_h_p0_05.yaml: 0268f4a65b8f629b3a4e0ebebae51b1fa6dd2c83eefeb934617610507994cd8b
    gait_m0_20_vy_m0_30_h_p0_05.npz: 8fbebf42f5f3194d8cb8aee3b352a53038d26b869a985a153530241d715b769b
    gait_m0_20_vy_m0_30_h_p0_05_fit.npz: 3d954037e138d47c4564a60eec7f4bbe344f11edd945d6af9e60eace8206adb9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.0
  problem_key: ff880237672ded23
  stem: gait_p0_00_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4432.9665678082365
    torque: 4318.3453487872175
    posture: 114.62121902101967
  solve_time_s: 3.807329216004291
  iterations: 7
  sha256:
    gait_p0_00_vy_m0_30_h_p0_05.yaml: 06443f10bf6735b12178b28e8b16599dbedf291e2389e367aafa56054fa43e78
    gait_p0_00_vy_m0_30_h_p0_05.npz: 9878aafd1bffd3f036cd60313e43753386ee284c5c2aed9406157f1b5a62937b
    gait_p0_00_vy_m0_30_h_p0_05_fit.npz: 92f49f7568e1ed254ba334e0ac857963d89c02817ce3cb786f4ecc601dbec3ea
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.2
  problem_key: cefd88ee5708d188
  stem: gait_p0_20_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4424.443538363182
    torque: 4314.886960243501
    posture: 109.55657811968123
  solve_time_s: 6.247322691997397
  iterations: 7
  sha256:
    gait_p0_20_vy_m0_30_h_p0_05.yaml: 79e83ccb266ca678335877e76ea084f23784ad9e9eb63cb7e98b5895c1b7fccf
    gait_p0_20_vy_m0_30_h_p0_05.npz: 2829d5c3d7f6ed333aa54fdf02303bc213831499f3fe27cfc10b4493617ca38d
    gait_p0_20_vy_m0_30_h_p0_05_fit.npz: 7074134454618ed6f481b7f6aa8f511b66aabca4239c54b2b907d896541e214b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.4
  problem_key: f36fb3cbbc8f7fa6
  stem: gait_p0_40_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4368.486374008826
    torque: 4260.2207248180275
    posture: 108.26564919079806
  solve_time_s: 10.97624070400343
  iterations: 12
  sha256:
    gait_p0_40_vy_m0_30_h_p0_05.yaml: 9eb56044d3e866d3dfcc24cde39c2ecba86ef6fe4a06b45a497ea01ba9cecdc6
    gait_p0_40_vy_m0_30_h_p0_05.npz: 2bdc32c809ba26ca5b65e236a0796cc8c358c2ea35c5fa141aac02fbbf37352e
    gait_p0_40_vy_m0_30_h_p0_05_fit.npz: 0c870578972d7bb585d7d108b0efae756e34e45d67245f85ea37f9bd49fdd43d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.5
  problem_key: 195782e98ec52948
  stem: gait_p0_50_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of +0.50 m/s, vy +0.30 m/s, h +0.05 m (was warm from
    +0.50 m/s, vy -0.30 m/s)
  cost:
    total: 4353.099921443317
    torque: 4205.005143589031
    posture: 148.09477785428527
  solve_time_s: 2.6730328659905354
  iterations: 10
  sha256:
    gait_p0_50_vy_m0_30_h_p0_05.yaml: 11b7b10335a1ab32f3f5d97d63cf2ffd4fd8937fe68c9a2b3c6df7c801ca7162
    gait_p0_50_vy_m0_30_h_p0_05.npz: d315db8cf97caa823fcc9798d5cba6defc8929390305fe7859eccdcb08445311
    gait_p0_50_vy_m0_30_h_p0_05_fit.npz: 2ea904f3d2aaa743460ca375afe0f7ec23c35ea045cc9fd7babf000433a02d71
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:9949
- speed_mps: 0.6
  problem_key: f9734575162f2488
  stem: gait_p0_60_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4397.510281827479
    torque: 4234.037119306438
    posture: 163.47316252104147
  solve_time_s: 9.10932137099735
  iterations: 12
  sha256:
    gait_p0_60_vy_m0_30_h_p0_05.yaml: decdda51943cfef601e0f553bd357536107fbe6d46e54b9307eb753d09da1644
    gait_p0_60_vy_m0_30_h_p0_05.npz: 874e773a7f634b4fed1c4ba59469d552d6f360b625ffb73731ad0532ca41ea62
    gait_p0_60_vy_m0_30_h_p0_05_fit.npz: 531abaaeece7d1f7d1395dee0ba36cdea649c487e62ba05b4c041265cc0d2ffc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.8
  problem_key: 7db5e9e395cf7b6e
  stem: gait_p0_80_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.20 m/s, h +0.05 m
  cost:
    total: 4532.222179558284
    torque: 4356.326660376617
    posture: 175.89551918166603
  solve_time_s: 6.046699508005986
  iterations: 12
  sha256:
    gait_p0_80_vy_m0_30_h_p0_05.yaml: 324b6207c0b77b0f07263e7d69f7216b5fb89d056c013e7c7d826a168fd4d57e
    gait_p0_80_vy_m0_30_h_p0_05.npz: 4810a34e2c78f2bdb54bec68094fca07bdd53d19b7773bed7a86561eed79f8d2
    gait_p0_80_vy_m0_30_h_p0_05_fit.npz: a361b7fc3b8bd701528c67321c32ce194b03b94730ea213b8141fa3ed1c65431
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 1.0
  problem_key: 7e3e174e6c562dd4
  stem: gait_p1_00_vy_m0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: cold; pair re-solved
  cost:
    total: 4711.1119643778675
    torque: 4527.118950139222
    posture: 183.99301423864677
  solve_time_s: 13.288504336996994
  iterations: 13
  sha256:
    gait_p1_00_vy_m0_30_h_p0_05.yaml: 4c8049a83208f6d37cc5576038fb99f77f1df1a6b80fd0076c5d39203a9fec79
    gait_p1_00_vy_m0_30_h_p0_05.npz: 6faaeaa07c540fe0dd4d4bd9c72a62148e3cef8cca3ff89a80af693522909407
    gait_p1_00_vy_m0_30_h_p0_05_fit.npz: c6bd50de6d7ddadd51eef136afe50c57cd6c4cf41573274e6220ad75b10ba160
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.3
    step_height_m: 0.05
  worker: vm:9492
- speed_mps: -1.0
  problem_key: c37f7d0356d3d12b
  stem: gait_m1_00_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4988.396338122062
    torque: 4814.3144961394555
    posture: 174.08184198260744
  solve_time_s: 30.048065190996567
  iterations: 33
  sha256:
    gait_m1_00_vy_m0_30_h_p0_10.yaml: 94884ebc72ea5e2766315e9564a64c6fc19ed7a6040195ae826b130057f8ea5c
    gait_m1_00_vy_m0_30_h_p0_10.npz: 92566d67d552fc22b75c6e2ba758a930437ad186f843dbaa26fcebf74931546d
    gait_m1_00_vy_m0_30_h_p0_10_fit.npz: 1b506c0b7f080e111c273715ef1f118440d7d7a59118beaa0f0721e10e34cf4f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: -0.8
  problem_key: be633d1e5ae4f833
  stem: gait_m0_80_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4838.321693873446
    torque: 4665.88628477476
    posture: 172.43540909868648
  solve_time_s: 18.842620524999802
  iterations: 21
  sha256:
    gait_m0_80_vy_m0_30_h_p0_10.yaml: fb32230f4668c9651fbffa8d6946d42711a84a164722e58cb90b4aabd2717bfd
    gait_m0_80_vy_m0_30_h_p0_10.npz: ee759ed85e24a6ecdb4c4f05bd8b8b616fe41b42ac75a6f0e99a10ba9f6a3123
    gait_m0_80_vy_m0_30_h_p0_10_fit.npz: 0a2ecd5b2fd5db373b7cae40d8ccd4b39bf6914442558245ca5f10f0ef5d14b0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: -0.6
  problem_key: 7fc4fdffa339ccbb
  stem: gait_m0_60_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.20 m/s, h +0.10 m; pair re-solved
  cost:
    total: 4737.983122587744
    torque: 4575.129387916109
    posture: 162.8537346716351
  solve_time_s: 13.222724792001827
  iterations: 11
  sha256:
    gait_m0_60_vy_m0_30_h_p0_10.yaml: 274e7364f8f22f75d5fd1dce853429f6755167741160dc27d0d106ad33380541
    gait_m0_60_vy_m0_30_h_p0_10.npz: 25a6835ec38348a217390696a8a8e98824a118f693473c35f2440f31e84d027a
    gait_m0_60_vy_m0_30_h_p0_10_fit.npz: 012928401819df819576a19231041ad3f954d1ef7b8f4e75ccfeaa0686feb6ea
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:9489
- speed_mps: -0.5
  problem_key: 584aba488ef442c8
  stem: gait_m0_50_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s, h +0.05 m; pair re-solved
  cost:
    total: 4710.543943182658
    torque: 4562.937961109714
    posture: 147.6059820729441
  solve_time_s: 2.5463724650035147
  iterations: 10
  sha256:
    gait_m0_50_vy_m0_30_h_p0_10.yaml: 6b9612e809319da3d8aedaf004e1e58898f59651850d68c16a97cdc66fae261e
    gait_m0_50_vy_m0_30_h_p0_10.npz: a7ec0d5eb9f540ab95fa1d1dc9fde6aa258679db2ae4cbea62a7d1cc599a029b
    gait_m0_50_vy_m0_30_h_p0_10_fit.npz: ef83f4bbb097148ac0cc801057ca53639f104f023b9a4f68db341564035939c8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:9949
- speed_mps: -0.4
  problem_key: 754b874c8a27122b
  stem: gait_m0_40_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4737.020402717946
    torque: 4625.582536896937
    posture: 111.43786582100901
  solve_time_s: 11.937741308000113
  iterations: 16
  sha256:
    gait_m0_40_vy_m0_30_h_p0_10.yaml: 2096963be2d2f0dca08c1e6bd401b2f50cd5cb633337190a5507164fff6c7d1f
    gait_m0_40_vy_m0_30_h_p0_10.npz: 86967f838a5679ec223bd15df3bc8a7a92cafbdcbd586fcc8645f0ad5bc0067a
    gait_m0_40_vy_m0_30_h_p0_10_fit.npz: 074abbce2b24f25251374057e579c1a4502e5632d270f55d321846b6291be5f4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: -0.2
  problem_key: 0c845f97a1b2ae3b
  stem: gait_m0_20_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4820.99854153655
    torque: 4706.732143123146
    posture: 114.26639841340403
  solve_time_s: 7.40042348899442
  iterations: 9
  sha256:
    gait_m0_20_vy_m0_30_h_p0_10.yaml: c8e9356ea354e151a608d405670a7676416cd2908a229d4b278882b45d656f41
    gait_m0_20_vy_m0_30_h_p0_10.npz: 6967d7bcd8c9943e1137bcab95b2fcbe9c0ffdd9767c803d803107b7b3fd7392
    gait_m0_20_vy_m0_30_h_p0_10_fit.npz: 67e52ff56e032b99cce535489f347c8c29e67d3689b16d1d03e4fc81f2873d7e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.0
  problem_key: 3ace668666f34b14
  stem: gait_p0_00_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4861.907808921608
    torque: 4741.109063159844
    posture: 120.79874576176411
  solve_time_s: 2.2220181330048945
  iterations: 7
  sha256:
    gait_p0_00_vy_m0_30_h_p0_10.yaml: d2fdc08ceb03e0ff1b7aaafb577a28546153c7720e236be1b5376bc91e3be123
    gait_p0_00_vy_m0_30_h_p0_10.npz: a0f49ddfad91304192dc824649d0c7c970644a263a5b8cb5760fdaf2e1b0bbe7
    gait_p0_00_vy_m0_30_h_p0_10_fit.npz: 58dec2009e147dc6e3528e4fd5d800f1bb7027d3c3d38cb5473c97701738435f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.2
  problem_key: cac4713e010ddfef
  stem: gait_p0_20_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4853.986516289571
    torque: 4737.720646771797
    posture: 116.26586951777506
  solve_time_s: 3.335188869998092
  iterations: 7
  sha256:
    gait_p0_20_vy_m0_30_h_p0_10.yaml: 67bb9a95b9eb9a64d6eaf627594e9fe0d8847ef2a66952e1f2ea32602e6514d7
    gait_p0_20_vy_m0_30_h_p0_10.npz: 012442df45e9abd7030abf083fed212bdd84dc87a079b37c9f6763aa97e0ac6a
    gait_p0_20_vy_m0_30_h_p0_10_fit.npz: c7cd5636ffb9465dd852110b50e16e7e0f128774f2427dce201356b3cd4f595b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.4
  problem_key: 7375728a8cf8d821
  stem: gait_p0_40_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4799.735631272417
    torque: 4683.978243347531
    posture: 115.75738792488517
  solve_time_s: 11.345765957004915
  iterations: 12
  sha256:
    gait_p0_40_vy_m0_30_h_p0_10.yaml: 8010a7e41e55ef5f454fbac7845276b41fd43092975e781a18f9e9884713e418
    gait_p0_40_vy_m0_30_h_p0_10.npz: 37d71116d72b640dcfd4c23a3c8fbebe5b4c04458223342203565a3c8d5a125c
    gait_p0_40_vy_m0_30_h_p0_10_fit.npz: 10681b731321fb31fa0013070dd694019e94a7b92a1d54b339f333981034f755
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.5
  problem_key: 764d27582b759c94
  stem: gait_p0_50_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of +0.50 m/s, vy +0.30 m/s, h +0.10 m (was warm from
    +0.50 m/s, vy -0.30 m/s, h +0.05 m)
  cost:
    total: 4790.376736734518
    torque: 4637.526897097279
    posture: 152.8498396372388
  solve_time_s: 2.8555500689981272
  iterations: 9
  sha256:
    gait_p0_50_vy_m0_30_h_p0_10.yaml: a2578f179b70ae3d543a09828553b4e618dbd9ccde1f860b1c52508906de5ea2
    gait_p0_50_vy_m0_30_h_p0_10.npz: 5ec12d7527a1a7139207352c5076b06d725cbd534c5de050f92cf03eb57dab94
    gait_p0_50_vy_m0_30_h_p0_10_fit.npz: c239327ca0be5465a326a4276a1ab8ee95fa15bde0bfaac7db1fd459d5efc4d5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:9949
- speed_mps: 0.6
  problem_key: 4e071713dc5657f6
  stem: gait_p0_60_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4834.21935657024
    torque: 4666.932422427699
    posture: 167.28693414254178
  solve_time_s: 6.490927077000379
  iterations: 9
  sha256:
    gait_p0_60_vy_m0_30_h_p0_10.yaml: 61fb23694442339f375cc20041061bc9f43cfb240ee03d1888e877067df193a2
    gait_p0_60_vy_m0_30_h_p0_10.npz: 35b479d4a57f4bc4fc2852cb4cc56d3fbca9641b2ce37747ee9f31fdd40adf89
    gait_p0_60_vy_m0_30_h_p0_10_fit.npz: c8ad41991067efca83ce0839a50dcaa63d366cb39f970bd0ab823ab9b8202654
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.8
  problem_key: 9d258aefc015536c
  stem: gait_p0_80_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 4966.853211759773
    torque: 4786.160288097272
    posture: 180.69292366250085
  solve_time_s: 6.9881446520012105
  iterations: 13
  sha256:
    gait_p0_80_vy_m0_30_h_p0_10.yaml: e96b96c0b90626e11b34f760e3fb89d405afa8282e66831f5209146f59a58b17
    gait_p0_80_vy_m0_30_h_p0_10.npz: a6a303e6a088e496dd6ccdbe02f7e034273958cf6222d5e1073cd0b186ef708e
    gait_p0_80_vy_m0_30_h_p0_10_fit.npz: 4939bf536a2eaf8ece98b81836ed6985c326aa06eca58c9f66436676a05dd74d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 1.0
  problem_key: 140a853067e378ca
  stem: gait_p1_00_vy_m0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.20 m/s, h +0.10 m
  cost:
    total: 5143.781234384153
    torque: 4952.937923771002
    posture: 190.8433106131516
  solve_time_s: 8.56436930700147
  iterations: 15
  sha256:
    gait_p1_00_vy_m0_30_h_p0_10.yaml: 4d0eef57bfb0bb44afc8783b26f4d77275ff621affe2e3ba9a183485c6e15d8c
    gait_p1_00_vy_m0_30_h_p0_10.npz: bc267509e780b80a11e2ef22d66c788ef2eaf155591cbde1c287303c9274e5e2
    gait_p1_00_vy_m0_30_h_p0_10_fit.npz: 931596ccb88b74a62f08e4f460e30ae120bc9b7157482fd38057d0efca798c54
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.3
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: -1.0
  problem_key: ff517b722c3fc362
  stem: gait_m1_00_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4571.378177503422
    torque: 4407.889670914276
    posture: 163.48850658914597
  solve_time_s: 18.759291009999288
  iterations: 22
  sha256:
    gait_m1_00_vy_m0_20_h_m0_10.yaml: 352e6187e76474e5f7e14ad7dff313f150c37fb92eb89a6a923c19047fcd8eb0
    gait_m1_00_vy_m0_20_h_m0_10.npz: 74e4813c0f17bfb6130c4fddb3108a162803f4eb6a1ff91e0d2b0c8fea810b3c
    gait_m1_00_vy_m0_20_h_m0_10_fit.npz: ab79d7db3951f0a4bdd8adf57c9e68d0a39c58a2870927dfa298378c6f40967a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:29666
- speed_mps: -0.8
  problem_key: a5e01d8255ccc2c3
  stem: gait_m0_80_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4432.73563535441
    torque: 4272.613343757701
    posture: 160.12229159670872
  solve_time_s: 13.163273731996014
  iterations: 13
  sha256:
    gait_m0_80_vy_m0_20_h_m0_10.yaml: 76e074bb922d032a11090cf8b12a584732717b1ed3c6433d5bf8f73197b43193
    gait_m0_80_vy_m0_20_h_m0_10.npz: de0306916c214e9d06003550cd069c4aec53c34d7fee78259dfd1f114286aaf6
    gait_m0_80_vy_m0_20_h_m0_10_fit.npz: 695c6983d268c7aaff8e8ec9160c86f35d4b7ba02868f17d354c973dc0942aa9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:29666
- speed_mps: -0.6
  problem_key: 3c09ea4812731e29
  stem: gait_m0_60_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4344.742996660048
    torque: 4189.941370801087
    posture: 154.8016258589616
  solve_time_s: 7.984472715004813
  iterations: 14
  sha256:
    gait_m0_60_vy_m0_20_h_m0_10.yaml: ed03be09cc3d03203d435503aca42d554ac281ef4ae54598b1e78659e6b4d229
    gait_m0_60_vy_m0_20_h_m0_10.npz: 277a7776c37b858e3dad616ae31b1635e128414cff56faed52ebd366c8e70ba0
    gait_m0_60_vy_m0_20_h_m0_10_fit.npz: de2606c5e3f36cee730863a0aa8a5616e7a00f162fc1a5fccb07b0dd51d909ed
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:29666
- speed_mps: -0.4
  problem_key: c7e7b36901044bb0
  stem: gait_m0_40_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4326.651600740089
    torque: 4223.79732876863
    posture: 102.85427197145847
  solve_time_s: 8.323392469996179
  iterations: 15
  sha256:
    gait_m0_40_vy_m0_20_h_m0_10.yaml: 31d2d7d47e41faa1a977b3d17c776f2b0cb31470b38f6a43765756a4d800b7a0
    gait_m0_40_vy_m0_20_h_m0_10.npz: 8f8e5116bfc0de565a021608526428adf5ba222c71e76b396c0ec340a26ef7cf
    gait_m0_40_vy_m0_20_h_m0_10_fit.npz: aa39d42de98657a8ea2628165d1f50de245d11c3f3924e68b81ca48b8de82a29
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: -0.2
  problem_key: 515c0dd6392f155b
  stem: gait_m0_20_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4400.512618976485
    torque: 4315.879451344674
    posture: 84.63316763181055
  solve_time_s: 8.696957484004088
  iterations: 10
  sha256:
    gait_m0_20_vy_m0_20_h_m0_10.yaml: d0923e7378a42d4cc43d0985c56647bf17e6e167340a59bd172ef3e069859f56
    gait_m0_20_vy_m0_20_h_m0_10.npz: a5032367d6d8a05fd36c46606f2e19eeb15b0e2adb2671bb6dec8e67bccdeac0
    gait_m0_20_vy_m0_20_h_m0_10_fit.npz: 801e6f52cd8d0ab4df2e2327f21be57211297c2d2260bc2115a6e31dd567ab0d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.0
  problem_key: a2b34fff8df6b4f1
  stem: gait_p0_00_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4446.691358614436
    torque: 4361.396167908799
    posture: 85.29519070563597
  solve_time_s: 5.5658191019974765
  iterations: 9
  sha256:
    gait_p0_00_vy_m0_20_h_m0_10.yaml: 52564f745077ecca02800b6729eed85df56ed193af4b9f1660a6d25aba9102d9
    gait_p0_00_vy_m0_20_h_m0_10.npz: fffa449b529944a59126a34828ee4b2de9bebfb33d4462a033dbb15682aafa60
    gait_p0_00_vy_m0_20_h_m0_10_fit.npz: f2d85eb476d51ddd5cafcdc077df015af55ce762c21a224da94dedde28101dca
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.2
  problem_key: 0b298465a684e171
  stem: gait_p0_20_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4456.3848650720665
    torque: 4371.450986100015
    posture: 84.93387897205054
  solve_time_s: 3.4606408789986745
  iterations: 9
  sha256:
    gait_p0_20_vy_m0_20_h_m0_10.yaml: 0c9d8caaf0190c20ffad0011df90e8f05d718cf732ad31dd75b9290c2b4a7bc5
    gait_p0_20_vy_m0_20_h_m0_10.npz: 3487ccf03992d54e7b3cd1d06d728b3af4bdd7354d86d17f7a5f749feb760fce
    gait_p0_20_vy_m0_20_h_m0_10_fit.npz: e5f8636272751f8c7b8a9613eaa89190eecbb276fcb4212e12065f3341004cb7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.4
  problem_key: ccb72bf5a2652e1b
  stem: gait_p0_40_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4437.67660447918
    torque: 4335.768405632136
    posture: 101.90819884704462
  solve_time_s: 5.212057626005844
  iterations: 11
  sha256:
    gait_p0_40_vy_m0_20_h_m0_10.yaml: 68cf38cde09a77aee35f22bb15bc689dc4f2a57dbc111f0d7005d1c281fda784
    gait_p0_40_vy_m0_20_h_m0_10.npz: ddbeb8313cb33ea3b895ba7cd1af51bd408ddb13d932ac79447c6a373d0d3aa4
    gait_p0_40_vy_m0_20_h_m0_10_fit.npz: 88ffb89414d05de264bc1933c62aa0b5e173567dd92aee3ad439fd5b2a4c0256
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.6
  problem_key: a47998f977884a56
  stem: gait_p0_60_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4509.239310266621
    torque: 4359.78624014126
    posture: 149.4530701253609
  solve_time_s: 9.612621741005569
  iterations: 13
  sha256:
    gait_p0_60_vy_m0_20_h_m0_10.yaml: 748368474e46315eff5886c26bcb323e528e9b1d9b210f751f631ff638bec4e9
    gait_p0_60_vy_m0_20_h_m0_10.npz: 52083ec26be8512de89fece825da1d92e1fca7c52f911fbc5ff3fc9a414c2bbc
    gait_p0_60_vy_m0_20_h_m0_10_fit.npz: 8f371b101cb1d4765b0343eefbb69bfc290ca21dd012a9904ecd212819286442
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.8
  problem_key: 3ae04806290f36f5
  stem: gait_p0_80_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4644.880406649842
    torque: 4491.201770542178
    posture: 153.6786361076645
  solve_time_s: 7.699335028002679
  iterations: 10
  sha256:
    gait_p0_80_vy_m0_20_h_m0_10.yaml: c0f8193ce9fbca7fa18a19a66259373b7b9c58211d820febed7bb8fc10a6a13e
    gait_p0_80_vy_m0_20_h_m0_10.npz: 910d95f77b8bc3f136fc5245f23e804c761ab221d017138459398dbcbf7ee62f
    gait_p0_80_vy_m0_20_h_m0_10_fit.npz: 3208494848a3c4a28031d95b2da34837b310d3a1afac5593ebcc5f98826e8e0a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 1.0
  problem_key: 01bf7e6cb833ce52
  stem: gait_p1_00_vy_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.10 m/s, h -0.10 m
  cost:
    total: 4812.327737950082
    torque: 4656.433625117041
    posture: 155.89411283304125
  solve_time_s: 8.357746484005474
  iterations: 11
  sha256:
    gait_p1_00_vy_m0_20_h_m0_10.yaml: 3161f4fdd73c40553712cc2dc1410d14a485ca4bbc3dc3bb7bb1dad2521ed68f
    gait_p1_00_vy_m0_20_h_m0_10.npz: a3fdf748d81c684d06ab0229c3e154481f14c4a00a64fc0a98f3b41075149e66
    gait_p1_00_vy_m0_20_h_m0_10_fit.npz: 45b4253ae3d5abe4d16a200562d70808df5ca1f006d68f4ac78ca5a8cc178983
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.2
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: -1.0
  problem_key: 0d270aac0bdc5e03
  stem: gait_m1_00_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4308.416808698888
    torque: 4153.247514968061
    posture: 155.16929373082746
  solve_time_s: 12.624590773004456
  iterations: 41
  sha256:
    gait_m1_00_vy_m0_20_h_m0_05.yaml: c7c1b5c88b7eddd1ea6a8c4b1cf0c7427afcc160e9c23def666ee65c895fdb71
    gait_m1_00_vy_m0_20_h_m0_05.npz: 6a23a8b848172d0b0fb9e53f2dc53a8cc3c3ce89ce7c6b4f2b4e139e61185058
    gait_m1_00_vy_m0_20_h_m0_05_fit.npz: 29b4ef2e3f4386d290cbfb147832297d9cbf088d478f4253208d1a4128e43cb3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:29666
- speed_mps: -0.8
  problem_key: 71a836a9eef41354
  stem: gait_m0_80_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4164.891100556055
    torque: 4012.640590729954
    posture: 152.2505098261005
  solve_time_s: 5.176858160004485
  iterations: 12
  sha256:
    gait_m0_80_vy_m0_20_h_m0_05.yaml: 04422f8b917259b616cdb702ecedbb72a0a925a1377a7df5a0536fdcff77c415
    gait_m0_80_vy_m0_20_h_m0_05.npz: e3933fd9236ad0fb474bcd7789ca7c53b0de74b8ad6ea8b2f193e64aaf637526
    gait_m0_80_vy_m0_20_h_m0_05_fit.npz: 3a57031664279ab5d134cc566392f79620385c726b1f21db1d7f45bd8270e71a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:29666
- speed_mps: -0.6
  problem_key: 5bbe3f6615c2578f
  stem: gait_m0_60_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4070.783673243486
    torque: 3923.2983229317088
    posture: 147.48535031177718
  solve_time_s: 14.709507120001945
  iterations: 14
  sha256:
    gait_m0_60_vy_m0_20_h_m0_05.yaml: 0a3d1775c1ab56cbbe257dae04b19680ea9d9ed7ec9800041ce305b1edcc186c
    gait_m0_60_vy_m0_20_h_m0_05.npz: 6116d9988dd367ab8b50615011385f0e55a168c1d4670dcc91d65e7fcdc15d1f
    gait_m0_60_vy_m0_20_h_m0_05_fit.npz: 0bd1dfda984efb3c5ceb5f742154ce817edb79ffecbeac33a66c90ba24e6ddc7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:29666
- speed_mps: -0.4
  problem_key: b43a896fec816e92
  stem: gait_m0_40_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4047.295004802727
    torque: 3949.6674023966125
    posture: 97.62760240611468
  solve_time_s: 9.725254386001325
  iterations: 14
  sha256:
    gait_m0_40_vy_m0_20_h_m0_05.yaml: 3759af9a89e1357a8c864e93198ff4578b6f6897d1e4c3b34111e82315e60ba0
    gait_m0_40_vy_m0_20_h_m0_05.npz: 69207ccd9613d33949adcd578b211ea9eff7edcd54908106c37bc235ce2bca34
    gait_m0_40_vy_m0_20_h_m0_05_fit.npz: 8ae0a33aa87e203e19c2c6870677ec32129ef44a9521d8df36ad605e30924486
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: -0.2
  problem_key: bbd2e9a52547761c
  stem: gait_m0_20_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4114.685984933854
    torque: 4034.403943213911
    posture: 80.28204171994369
  solve_time_s: 7.0278136230044765
  iterations: 9
  sha256:
    gait_m0_20_vy_m0_20_h_m0_05.yaml: 8b46c2e43cbbe78014d58777a30555c5e6484ae2d119a1513d46ae00ca2e1ad1
    gait_m0_20_vy_m0_20_h_m0_05.npz: 09cc8a950bdda526ca4113907e9f89b5d64e73f353857566b46d131ad635cf7c
    gait_m0_20_vy_m0_20_h_m0_05_fit.npz: 86ee37fc237e6809959de1b0233d9e35c4968bdb3685b3e326ea8ac79a011620
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.0
  problem_key: 42bd4cdd0819f44c
  stem: gait_p0_00_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4155.542731893327
    torque: 4074.1721495604493
    posture: 81.37058233287775
  solve_time_s: 4.148742919001961
  iterations: 8
  sha256:
    gait_p0_00_vy_m0_20_h_m0_05.yaml: 35b2f4025f2b84c5a4ad61e2ef28aa9268c6a6d4e994dd9a916c37c642eae178
    gait_p0_00_vy_m0_20_h_m0_05.npz: e4f3cfadd1910b7070c6a2e56ed9f26aab9f0a71d932ace61938496dd5bdf762
    gait_p0_00_vy_m0_20_h_m0_05_fit.npz: e47fc887a4016e9a527e2b30ecc44ee8c34f0f903bf32563f6038829ebcace2a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.2
  problem_key: b3d795d01efae7ce
  stem: gait_p0_20_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4161.366007113174
    torque: 4079.700797546532
    posture: 81.66520956664165
  solve_time_s: 3.9634950350009603
  iterations: 8
  sha256:
    gait_p0_20_vy_m0_20_h_m0_05.yaml: 818c15db96b90f118dbadd7cc931fc771cdd01556a373628e6632cb41f293f9e
    gait_p0_20_vy_m0_20_h_m0_05.npz: 22e853abe938f257b97d83193130642c9744d8f3f342f89a485dcdaa8af8d02c
    gait_p0_20_vy_m0_20_h_m0_05_fit.npz: 89e460577a7fa7eec55583a4e610a5ebfff77d3fa5fc297a2988a9f97b7ab79c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.4
  problem_key: 94f7ce77c832c230
  stem: gait_p0_40_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4139.327569485063
    torque: 4040.136376470117
    posture: 99.1911930149459
  solve_time_s: 7.914726975999656
  iterations: 11
  sha256:
    gait_p0_40_vy_m0_20_h_m0_05.yaml: 306165b898fe5bc0dbcec6ef0ed70ac223e67bf2cf293b658b240b96e5f7e1cf
    gait_p0_40_vy_m0_20_h_m0_05.npz: 4bced21f82d4fa626f2da65d38d662cd03b2c3686af87c953e0e9e8b87ffd43e
    gait_p0_40_vy_m0_20_h_m0_05_fit.npz: 9d16ebd41653399066bc69176358902adc1f54adfba0158b3019c1d0a544db2f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.6
  problem_key: 425e9382eee6365e
  stem: gait_p0_60_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4206.913578592205
    torque: 4059.916834950886
    posture: 146.99674364131914
  solve_time_s: 10.29965543099388
  iterations: 12
  sha256:
    gait_p0_60_vy_m0_20_h_m0_05.yaml: 2d0b1bc15354ba96ae45d5b6c7086073de4af7de2bd3023b0bb8613ac9adcb98
    gait_p0_60_vy_m0_20_h_m0_05.npz: bd283072888083f1d6529180dd28a05563d0043f3842927f48383fae0aa67342
    gait_p0_60_vy_m0_20_h_m0_05_fit.npz: 5669258249934efa46cd21d0c474fcadec543e45bc1d561d77fc83242dcbc4ad
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.8
  problem_key: e6df324ed902b6e6
  stem: gait_p0_80_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4340.16556663857
    torque: 4188.300667246833
    posture: 151.86489939173765
  solve_time_s: 9.359509349997097
  iterations: 12
  sha256:
    gait_p0_80_vy_m0_20_h_m0_05.yaml: 584b4147bacbd2558adbd40dc73896302c614ee2e83ad7472c0d82b0bfb9d1a8
    gait_p0_80_vy_m0_20_h_m0_05.npz: 9f480332e33bc58b02ee31f393e677b811eba4556c66837d9ecac0a366f6c92c
    gait_p0_80_vy_m0_20_h_m0_05_fit.npz: 98c925e4c29dd96f46776cda9dfd32cfb8680c1108076d100ee2950dcb0d9d65
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 1.0
  problem_key: 1a0de36cb21df217
  stem: gait_p1_00_vy_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.10 m/s, h -0.05 m
  cost:
    total: 4506.360487063355
    torque: 4351.745459382814
    posture: 154.61502768054103
  solve_time_s: 9.37508030400204
  iterations: 11
  sha256:
    gait_p1_00_vy_m0_20_h_m0_05.yaml: 17eb1b65ca80b861a85dc82f602af43508f1856e79523a8d662edf682a5d054f
    gait_p1_00_vy_m0_20_h_m0_05.npz: 12afbfbc91df2fba93f70779df45d7d60933b2be84c6b9adb6222f9a9d1aac1b
    gait_p1_00_vy_m0_20_h_m0_05_fit.npz: d34ff17ea22205ae3f21f0f5d0a9c7aae94e4d44691975fbd60567478ad36266
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.2
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: -1.0
  problem_key: 5022dc9c03151c96
  stem: gait_m1_00_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.10 m/s
  cost:
    total: 4074.283729345195
    torque: 3926.128446865596
    posture: 148.15528247959892
  solve_time_s: 17.188220442003512
  iterations: 39
  sha256:
    gait_m1_00_vy_m0_20.yaml: d2b2a408fae3eb20a5a6e4f1d0fd0ccec096780e1857da168aa0291f4644f515
    gait_m1_00_vy_m0_20.npz: 1a0962ea5910c0026b9726f13bedd51ae70c69e0e7a4ac64050109c32dfa39a2
    gait_m1_00_vy_m0_20_fit.npz: f2b7a29d47ad003228b961229cc838a334fad8d3798b8f4f0489c5e4f16542e5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:29666
- speed_mps: -0.8
  problem_key: 450e294d92eed6d4
  stem: gait_m0_80_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.10 m/s
  cost:
    total: 3913.6493473513688
    torque: 3766.3058459745635
    posture: 147.3435013768052
  solve_time_s: 32.79980556000373
  iterations: 48
  sha256:
    gait_m0_80_vy_m0_20.yaml: abbe94f9af237776412d78e0154bbea5ac3e721f8a61652d76ae53c67e488e7f
    gait_m0_80_vy_m0_20.npz: 66424097e634edbf492b9f8511dca0b76367840fc9d18f09bce7f3d81c653c64
    gait_m0_80_vy_m0_20_fit.npz: 091f514e81798aacaeaf9b9f0df320b75d6731d8fa507146311b6ed9db38dd9d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:29666
- speed_mps: -0.6
  problem_key: d040c45e62492f8b
  stem: gait_m0_60_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.10 m/s
  cost:
    total: 3800.59133875309
    torque: 3657.8061911788527
    posture: 142.78514757423736
  solve_time_s: 18.142732744003297
  iterations: 18
  sha256:
    gait_m0_60_vy_m0_20.yaml: 62c73404cd1da0f073974a03346f5389f0c1438950ed2fb621247cccc966b089
    gait_m0_60_vy_m0_20.npz: 87a16152c365a45d91db57d7ba29dbeecc5ef5cf2f39e01057e3a6c988a1b26c
    gait_m0_60_vy_m0_20_fit.npz: a514d3c1b7b9a1c8fde08ee1c346c01a825e1966d67d77a40bb4a8166a163e4c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: -0.5
  problem_key: f466ea4effe767a9
  stem: gait_m0_50_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.20 m/s; pair re-solved
  cost:
    total: 3764.193128562409
    torque: 3632.157256011552
    posture: 132.03587255085733
  solve_time_s: 4.503528022003593
  iterations: 18
  sha256:
    gait_m0_50_vy_m0_20.yaml: cabbc3da66f013574c9afe5358e8dcb8180978d2fb85a0fae62af8b56cd7581a
    gait_m0_50_vy_m0_20.npz: 45618d6c7626017a403d86f78b01233d098f4500676025069ab28837295153a8
    gait_m0_50_vy_m0_20_fit.npz: 198ae1089cd360191cd0f71dfea202ffed5830b70c6c89c963683d4d1ecb59b3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:10121
- speed_mps: -0.4
  problem_key: 7c4ba233f61263a2
  stem: gait_m0_40_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.10 m/s; pair re-solved
  cost:
    total: 3765.025668426519
    torque: 3673.969949417484
    posture: 91.05571900903513
  solve_time_s: 11.293102242001623
  iterations: 14
  sha256:
    gait_m0_40_vy_m0_20.yaml: ec6c297b0d5b5672942c54a47d217159a27131268db0d3f730228d0e99a159fa
    gait_m0_40_vy_m0_20.npz: b3d7eb5f6fea626303d10f3c839c77c35c210b9433844d8dbee214df8a83f1f6
    gait_m0_40_vy_m0_20_fit.npz: 1c6119f004c32f0a6376b047d38e863572ac8b8f90a445f49267adab126c955f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:9492
- speed_mps: -0.2
  problem_key: 3f25c704430babb3
  stem: gait_m0_20_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.10 m/s
  cost:
    total: 3825.1821531983423
    torque: 3753.401350833945
    posture: 71.78080236439715
  solve_time_s: 5.029320982997888
  iterations: 12
  sha256:
    gait_m0_20_vy_m0_20.yaml: 47b04e2561a81bbe5d4fb256f4363e2960a6f1a5dc5bd180671a5c09402cea32
    gait_m0_20_vy_m0_20.npz: 18b2e3fbecda4c53d9526c039523cb9811e1e53707bcf51ba7f58464b284e505
    gait_m0_20_vy_m0_20_fit.npz: 922bad482ee6013b75127b28c1219127ddfdf7b0446cd5b90f4cf3a3012b92a3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.0
  problem_key: 80b95bf87254d7be
  stem: gait_p0_00_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.10 m/s
  cost:
    total: 3859.8574797477067
    torque: 3787.7572038735148
    posture: 72.10027587419171
  solve_time_s: 5.833328172004258
  iterations: 11
  sha256:
    gait_p0_00_vy_m0_20.yaml: c34457cd3c18d0e874a6559c2e8caf8be4276567c6cfd33416573d9876b641a3
    gait_p0_00_vy_m0_20.npz: 5823ec0e755afde951e2f6eda99c4162ad43e671ed9073c72d8f17afcf7427b0
    gait_p0_00_vy_m0_20_fit.npz: 1d4ba26cd9902bb844fb62778248f161f16bc5b8721cbf85f724840bde2295fc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.2
  problem_key: c76735fc1bfd1251
  stem: gait_p0_20_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.10 m/s
  cost:
    total: 3857.4845320806753
    torque: 3785.050189486731
    posture: 72.43434259394374
  solve_time_s: 5.452798983998946
  iterations: 11
  sha256:
    gait_p0_20_vy_m0_20.yaml: e119af31eb4a568e14c0917ba903b9f0148b1c891727c75c01e6b1e408725b71
    gait_p0_20_vy_m0_20.npz: bfa91762473959b38c91bd0e9070b9c2f290f932b71935673fb7f20cd7b3f4cb
    gait_p0_20_vy_m0_20_fit.npz: f274a7cb2dfbeaa74e23dcfbfed5d7205e0720f9e1553a4c5babe2ac4d41fedb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.4
  problem_key: 5545386b2f4a13c3
  stem: gait_p0_40_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.10 m/s
  cost:
    total: 3827.0283965825893
    torque: 3737.223125936922
    posture: 89.80527064566782
  solve_time_s: 10.567945995004266
  iterations: 11
  sha256:
    gait_p0_40_vy_m0_20.yaml: 5b982fc324830c055496a556a97a51a9704c581d48c18f993a3d36a7449ab54b
    gait_p0_40_vy_m0_20.npz: 55b86a115aa4139f2fcb66f5c1567ebb4dff7b8fe3db9fb102be9ce52e828be1
    gait_p0_40_vy_m0_20_fit.npz: c38faa9f4927c8a22417249025a7346636a34944b0b8d9c95ad5b37484da35d5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.5
  problem_key: 13ff2f41b105f737
  stem: gait_p0_50_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.20 m/s
  cost:
    total: 3841.328510127361
    torque: 3709.729510023363
    posture: 131.59900010399767
  solve_time_s: 4.111704341004952
  iterations: 16
  sha256:
    gait_p0_50_vy_m0_20.yaml: c41c48dce4c668d1d9b2ddfee7e44a08b61f59da458313c21f17d4641f4b76b6
    gait_p0_50_vy_m0_20.npz: d9358644f3f4f1a81e8beef8a196794e3516429fd1d9b1f6faf8e98f2fc46179
    gait_p0_50_vy_m0_20_fit.npz: 15321bb7f086341995a2058653f5e49aa0487f237bb035f3a8c2ca6cd21488a1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:10013
- speed_mps: 0.6
  problem_key: 1a560eaadd2b61bd
  stem: gait_p0_60_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.10 m/s
  cost:
    total: 3894.748770785757
    torque: 3754.2367947305356
    posture: 140.5119760552216
  solve_time_s: 10.544180309996591
  iterations: 13
  sha256:
    gait_p0_60_vy_m0_20.yaml: b224e0bdfba0828c6fa8fa55308e35187442f7e5cc1db4bca44119fe60551768
    gait_p0_60_vy_m0_20.npz: 402da10e71b991b1edfab8b2dac299700f14dc76e00b313193133dfa1e2b078b
    gait_p0_60_vy_m0_20_fit.npz: 089c33ede247efab1d35c01a6312e24fdd17810a6fd97b3accdb82236048e9bc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.8
  problem_key: d00f90206e8d330e
  stem: gait_p0_80_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.10 m/s
  cost:
    total: 4040.8746074354567
    torque: 3894.1316785753133
    posture: 146.74292886014356
  solve_time_s: 9.118101705003937
  iterations: 11
  sha256:
    gait_p0_80_vy_m0_20.yaml: 4a764f24b89a3ae7b3f121fed5080659d36573c25524e539885b112bc8049c3d
    gait_p0_80_vy_m0_20.npz: 45aed1e3873b61e944295cb817a7c50e1284afeb63c37daf7051589193702440
    gait_p0_80_vy_m0_20_fit.npz: 9b0ca49398449da107629be90508d9eed9f6a52471bb5c512859d53c7d6004a7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 1.0
  problem_key: 7d7134738b10c360
  stem: gait_p1_00_vy_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.10 m/s
  cost:
    total: 4228.5469818116235
    torque: 4076.8281648343186
    posture: 151.7188169773054
  solve_time_s: 5.423770446999697
  iterations: 11
  sha256:
    gait_p1_00_vy_m0_20.yaml: 1e8ac22f3e4d5540461ba496ae34e861bcaac49cd21be6ab46c030b37c063c6e
    gait_p1_00_vy_m0_20.npz: 629501043f22cbebadfcc71695d86d584701d202ef903991389a66f6f78fd26b
    gait_p1_00_vy_m0_20_fit.npz: 75f138f6d00517ad53862183c6c9a077d171581d446be9e0bb6381e1fda60086
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.2
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: -1.0
  problem_key: 8d642392e6741b64
  stem: gait_m1_00_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4516.844364566489
    torque: 4368.49979090156
    posture: 148.3445736649287
  solve_time_s: 10.700377778994152
  iterations: 15
  sha256:
    gait_m1_00_vy_m0_20_h_p0_05.yaml: 163dc3b58f56394d18efcb8cd7b9f3f13bbb5509d0cb273da40cb220393abc3b
    gait_m1_00_vy_m0_20_h_p0_05.npz: 52db673a208302a45a4a8b9ec4cb5f8b989b11cc61810d5750476f302b0f6300
    gait_m1_00_vy_m0_20_h_p0_05_fit.npz: 3293352e9873440b6c58c4abeaee829f13c5c2f5e03963d889e68ba4d4296b34
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: -0.8
  problem_key: 5dbb7cac0d6c707a
  stem: gait_m0_80_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4361.425578782163
    torque: 4213.631245648864
    posture: 147.794333133299
  solve_time_s: 27.48409182100295
  iterations: 31
  sha256:
    gait_m0_80_vy_m0_20_h_p0_05.yaml: a88e020fd292078527a6bf51c16b5214b70cdd3a137515328e5c708055ae863c
    gait_m0_80_vy_m0_20_h_p0_05.npz: 9ac5c81be7f0794b9f4a405a948a153506ba5102c3d3ebe51c5eb94ea6c5f1e1
    gait_m0_80_vy_m0_20_h_p0_05_fit.npz: c933dbd3c9e6ac66b2c23763f415a874ddc09f877dfba93f237beb2be620ddbb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: -0.6
  problem_key: d5a2443805cdabe0
  stem: gait_m0_60_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4252.2904532159155
    torque: 4108.648338080024
    posture: 143.64211513589254
  solve_time_s: 8.890669361993787
  iterations: 14
  sha256:
    gait_m0_60_vy_m0_20_h_p0_05.yaml: e19aa6ae0da7e6370f802ad9ed3ededd5340bb2f0261bc4ef1784d48da814a02
    gait_m0_60_vy_m0_20_h_p0_05.npz: 435c18f20c8c33f92d940cc7bc51b528357d868bdf64457828c6b0ddb4f7481a
    gait_m0_60_vy_m0_20_h_p0_05_fit.npz: a946bf06cadf45395f3ff0fec3a3efdd373c9fe138bd66a4c969bb1e44e1fd3c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: -0.4
  problem_key: f260a5695c5a50ca
  stem: gait_m0_40_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4209.688293468038
    torque: 4111.043669597675
    posture: 98.64462387036258
  solve_time_s: 13.9130267799992
  iterations: 21
  sha256:
    gait_m0_40_vy_m0_20_h_p0_05.yaml: c54d6784ce5835ad91353480319aa2aeae43be88476f87f4aee37657ea639512
    gait_m0_40_vy_m0_20_h_p0_05.npz: ccd53a16dba3d1857988d2027e18d53ad38c13642e0e73dcb23c8e3a4e6a69a5
    gait_m0_40_vy_m0_20_h_p0_05_fit.npz: 4aa2a0f0c75267076646417722f6a5d5ec39d8fd32485ad696945cc1e9c9f6ab
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: -0.2
  problem_key: 907272eb712de309
  stem: gait_m0_20_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4259.372905595078
    torque: 4178.813146388351
    posture: 80.5597592067266
  solve_time_s: 8.966413878995809
  iterations: 11
  sha256:
    gait_m0_20_vy_m0_20_h_p0_05.yaml: 8aa09296184619f39810a78ca5dd265a1cb0dd8fd1cf230e4167b96677538488
    gait_m0_20_vy_m0_20_h_p0_05.npz: 5badcb8ca492ce41e9d92fb30165566eefb80075ec146f605e024a745bdafc27
    gait_m0_20_vy_m0_20_h_p0_05_fit.npz: acd171d18e90dca1deb26b9c9353fa7d21372cca48975c64c95734bd7fbbf3eb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.0
  problem_key: d30161cffa0590a4
  stem: gait_p0_00_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4289.388255659967
    torque: 4208.568830612454
    posture: 80.8194250475135
  solve_time_s: 3.954259277001256
  iterations: 8
  sha256:
    gait_p0_00_vy_m0_20_h_p0_05.yaml: 73c5676581cb3046dd9b91a9ecd4b335356d4108f4580666bd8529c2e39df2b9
    gait_p0_00_vy_m0_20_h_p0_05.npz: bf732c6054d5ac728033b3c79af9dd4ae184914135af16226c3c5c9850d88270
    gait_p0_00_vy_m0_20_h_p0_05_fit.npz: ea94c74276386f73450ab9c9781757958142c6900650dd51b97c3ab402a33be1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.2
  problem_key: 661f74f2eec58685
  stem: gait_p0_20_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4289.170355541019
    torque: 4208.270574038268
    posture: 80.8997815027511
  solve_time_s: 7.177955017003114
  iterations: 8
  sha256:
    gait_p0_20_vy_m0_20_h_p0_05.yaml: f1b08b2672a34f2d2601828dc1f4cb52dba2d81c5a444823c478dbeda098d659
    gait_p0_20_vy_m0_20_h_p0_05.npz: f0cedbf6d991e0b9d219abf3644d39fbf0ae7d228ceeedaf9246d936d5ec59e2
    gait_p0_20_vy_m0_20_h_p0_05_fit.npz: 5a2b2c58d3cca01131b0f2ab23f57b7494524ca5113774d7e87bd565364cbcca
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.4
  problem_key: a8ad6ef10bdc45b7
  stem: gait_p0_40_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4267.16502469737
    torque: 4168.065984423607
    posture: 99.09904027376334
  solve_time_s: 8.209274405002361
  iterations: 10
  sha256:
    gait_p0_40_vy_m0_20_h_p0_05.yaml: 3e1cb8116174d4297d51c1a1f17a53c021279ffcd51bcba040ca23fed3e1a29a
    gait_p0_40_vy_m0_20_h_p0_05.npz: 3db341e5682bbab19246ba1a6d09f84d42ccb2d446cb6d1b7655ff09e42678d4
    gait_p0_40_vy_m0_20_h_p0_05_fit.npz: 55765ffb2e10aa2abac35b38fc2d5b49c52d45f1715fdc3e76dc0d9c3fff2d5e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.6
  problem_key: dcddd54e4b6e0f40
  stem: gait_p0_60_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4339.55044921678
    torque: 4192.945528873968
    posture: 146.60492034281282
  solve_time_s: 9.532022578001488
  iterations: 12
  sha256:
    gait_p0_60_vy_m0_20_h_p0_05.yaml: 075ae8210f778861d15cb5a5f6dfa771223e7ca787fd1835be5d631b14d15aa3
    gait_p0_60_vy_m0_20_h_p0_05.npz: 0e8883ec3b7cd558f75938a5087b9926417f8797b99860c19e9f7e8089a396e8
    gait_p0_60_vy_m0_20_h_p0_05_fit.npz: 05a722d11e48bd6af19c27582d8f53fe00477ad921d44a5e75737d3f9a6ab513
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.8
  problem_key: a9e92d774d32796b
  stem: gait_p0_80_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4479.6818414303325
    torque: 4325.473980519124
    posture: 154.2078609112083
  solve_time_s: 3.480334371000936
  iterations: 12
  sha256:
    gait_p0_80_vy_m0_20_h_p0_05.yaml: 053b5caa27781bb341e3b16d15de194b9c1f3635f93c9209885a5ff2f24f78f3
    gait_p0_80_vy_m0_20_h_p0_05.npz: ec291284576456356f3067e66de49ab6ebb434eede479da910a14f7691cc2393
    gait_p0_80_vy_m0_20_h_p0_05_fit.npz: 95ba2c11e1b0471589f8cc484e7bb6c5bf0271a04f60390e0bacb1070b1a0148
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 1.0
  problem_key: 74eb27fee56a94d9
  stem: gait_p1_00_vy_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.10 m/s, h +0.05 m
  cost:
    total: 4661.241077309326
    torque: 4501.33393835324
    posture: 159.90713895608607
  solve_time_s: 5.007353665001574
  iterations: 12
  sha256:
    gait_p1_00_vy_m0_20_h_p0_05.yaml: 337acb4de758c2a71cb7e51cf8790dcbd854a0c0fc64d24fe6cc77c62c16c88a
    gait_p1_00_vy_m0_20_h_p0_05.npz: 3f5a740d62b15a5457c035936e70e0dced8b1e268c21bb17726afde3d06d5574
    gait_p1_00_vy_m0_20_h_p0_05_fit.npz: 13c028a561264d6e6d06a92ab0e17cb7497d467a726d08d6aa650e6ad67664e1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.2
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: -1.0
  problem_key: a79bfb91cb1334e4
  stem: gait_m1_00_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4940.706993955224
    torque: 4792.397401930713
    posture: 148.30959202450975
  solve_time_s: 12.751217551995069
  iterations: 17
  sha256:
    gait_m1_00_vy_m0_20_h_p0_10.yaml: 35bcd96bfb4ac8a5a347cc1a3c3edfc0398051b18a57ec84c0c74da108910c23
    gait_m1_00_vy_m0_20_h_p0_10.npz: e0a5dd8306b7b75ab1fee0f4c28705d360743f9825ef4a27261ac7f7463d3cf9
    gait_m1_00_vy_m0_20_h_p0_10_fit.npz: fe213202caebf7450edde8bab7e2dda2c9349177c71b5608edd2fa2731c4cb9c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: -0.8
  problem_key: be0809de713a6ba9
  stem: gait_m0_80_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4788.637752481951
    torque: 4640.557024805983
    posture: 148.0807276759678
  solve_time_s: 21.17084342999442
  iterations: 45
  sha256:
    gait_m0_80_vy_m0_20_h_p0_10.yaml: 8a3e216338f7770c1c92d08f4b3b037c9adca887e552da05fbabe6a97f5d5699
    gait_m0_80_vy_m0_20_h_p0_10.npz: 8fdd7a700ce757c530bacf6e9110635ebffb1703872ebdf86e240f348b212f36
    gait_m0_80_vy_m0_20_h_p0_10_fit.npz: a4db8d03e755351f18535dad30ff41ca00000507dc6e831102ec5c43950d93de
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: -0.6
  problem_key: 0e2d7dd55ad01f84
  stem: gait_m0_60_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy -0.10 m/s, h +0.10 m; pair re-solved
  cost:
    total: 4682.485004467768
    torque: 4538.664236216835
    posture: 143.8207682509334
  solve_time_s: 3.522247804001381
  iterations: 1
  sha256:
    gait_m0_60_vy_m0_20_h_p0_10.yaml: ad67053d5ac2de06dbdcbe54b49b0dcbd5b74ec4973fbdd1791ddea3f31eb766
    gait_m0_60_vy_m0_20_h_p0_10.npz: 6a2757fbb1960485e1cefdc3d4d999895b757b2cdb61d9c4a36600f6ef6b3f09
    gait_m0_60_vy_m0_20_h_p0_10_fit.npz: 3ca2d4aca8c79b0b4ee29a9c032b5c72fbac255b4c1926e94b80be9f3b1eedbe
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:9489
- speed_mps: -0.4
  problem_key: a53968b8f80f94b9
  stem: gait_m0_40_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4640.128739146328
    torque: 4537.505575878722
    posture: 102.62316326760597
  solve_time_s: 31.916753104000236
  iterations: 36
  sha256:
    gait_m0_40_vy_m0_20_h_p0_10.yaml: 7fe023a22011865fa3d4d8bdaac5c8c73e1a90e8c674dc3a26e8f4f0226f435b
    gait_m0_40_vy_m0_20_h_p0_10.npz: 76770ecc78c0b5ae306e0244e8d8523099e4b02256afbfdabbd71f40381ec343
    gait_m0_40_vy_m0_20_h_p0_10_fit.npz: b799673003aeb36a012d1ce3ee099b9e840c0f00b45f51fef7a12991ac0a609a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: -0.2
  problem_key: 2cc6b60258bd0035
  stem: gait_m0_20_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4686.823544116285
    torque: 4602.130726125393
    posture: 84.69281799089296
  solve_time_s: 6.1379095330048585
  iterations: 9
  sha256:
    gait_m0_20_vy_m0_20_h_p0_10.yaml: 65ded214217445e410acf86c67293a68608fb64d950751f65fe8bb8a84ba8407
    gait_m0_20_vy_m0_20_h_p0_10.npz: c1bda2d1ca114d88edf5d8e1e6dc2c72315619d3773e4ecca8fcfd7a3f37b427
    gait_m0_20_vy_m0_20_h_p0_10_fit.npz: ebb505ac8f9b967d049d8fea20cad12f659ee38fd3b40c9dce881390bb7962d1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.0
  problem_key: fac1c972e5286387
  stem: gait_p0_00_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4717.622816512666
    torque: 4632.23805837795
    posture: 85.38475813471563
  solve_time_s: 2.5022377139976015
  iterations: 9
  sha256:
    gait_p0_00_vy_m0_20_h_p0_10.yaml: 939aaa3f72de501ffeec46411bd7a79df8929a73c586c6bc3e0435a63c946df8
    gait_p0_00_vy_m0_20_h_p0_10.npz: 9568c28fc16146575fa9579642c9b83b821d932db95e33a87d8783672c22eb08
    gait_p0_00_vy_m0_20_h_p0_10_fit.npz: efe8c6791e65e1fdcb378bcf9e18ff2a30104d51d589c09af1f5e09980cbf2fc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.2
  problem_key: 4a9531de314a274f
  stem: gait_p0_20_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4718.190540651358
    torque: 4632.05170041217
    posture: 86.13884023918699
  solve_time_s: 3.662347151002905
  iterations: 7
  sha256:
    gait_p0_20_vy_m0_20_h_p0_10.yaml: 445b5aa762d6d502d70b1247a5602d95e5987d51198544b62ca5c8840129b349
    gait_p0_20_vy_m0_20_h_p0_10.npz: 23bcd45439afcf83ef037ead61afba67647d9eb9874feca02e52f3ebb9e01f45
    gait_p0_20_vy_m0_20_h_p0_10_fit.npz: 0bb499c4494a6559f9e855626b48981c7c57bc14da126da12f617bf8de5d2772
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.4
  problem_key: 429daf38ed0ac79e
  stem: gait_p0_40_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4698.857817239557
    torque: 4593.12693605962
    posture: 105.73088117993755
  solve_time_s: 7.23352736599918
  iterations: 11
  sha256:
    gait_p0_40_vy_m0_20_h_p0_10.yaml: fe2852afa910b95843aca4026e288cb4c5468de29a4ea0bf69c8848d1a71148c
    gait_p0_40_vy_m0_20_h_p0_10.npz: 86e310dcd12f0b00df032d1d66b62851ca11611b762346523977771cc4c86aaf
    gait_p0_40_vy_m0_20_h_p0_10_fit.npz: a4e249d33f0acc7c410663e43764cd18db0cd5b43ad759440118c82fde5f03cd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.6
  problem_key: cf0e5900588927a1
  stem: gait_p0_60_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4773.962261551585
    torque: 4624.439407828093
    posture: 149.52285372349124
  solve_time_s: 7.409345970998402
  iterations: 10
  sha256:
    gait_p0_60_vy_m0_20_h_p0_10.yaml: 466ae1c3d8afe87b74b0f6f6338477591b097f7d66d89d84c08ae25a49d0120f
    gait_p0_60_vy_m0_20_h_p0_10.npz: 804d99fa5156f3738100efc98a4ae3d26c8ef9d8f2c7837baff896f062186ee7
    gait_p0_60_vy_m0_20_h_p0_10_fit.npz: 1e26e89aa045d78a414d4bc5124e373724eca828044572463e3894d0f86f5640
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.8
  problem_key: c777e54ccbfea0dc
  stem: gait_p0_80_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 4912.1563396800575
    torque: 4751.676121974465
    posture: 160.4802177055924
  solve_time_s: 3.2682659850033815
  iterations: 13
  sha256:
    gait_p0_80_vy_m0_20_h_p0_10.yaml: cf4e55ed43f937e5b9564a641ed32557cac18f28f000c1a13afe372935d9f0ca
    gait_p0_80_vy_m0_20_h_p0_10.npz: defaf33535187c79331b75ddbb0ecc6e7c55d39302fadabcfd899533e7de1df4
    gait_p0_80_vy_m0_20_h_p0_10_fit.npz: 23b93457de6eff2adbbc61b6cb0ec0671d9f3256bc527cfd9cc917d26dd11c6c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 1.0
  problem_key: d75d4d7be61f248f
  stem: gait_p1_00_vy_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy -0.10 m/s, h +0.10 m
  cost:
    total: 5091.579198371055
    torque: 4923.638241208417
    posture: 167.94095716263806
  solve_time_s: 7.889893403000315
  iterations: 13
  sha256:
    gait_p1_00_vy_m0_20_h_p0_10.yaml: 85717a518c06a0d70dd891d4a2c844d7e1d112538d813620abf5240ab5b7a287
    gait_p1_00_vy_m0_20_h_p0_10.npz: 226f3f7a95812394bc7368df1c1fb96c70fa48dea4f4a48ed6a77e97ceffe190
    gait_p1_00_vy_m0_20_h_p0_10_fit.npz: 6c087fbbdcc776806441ca967227d6f2ad3fbe1310150a5b7e17e6c4f213c6cd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.2
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: -1.0
  problem_key: cd5c272b1a56a106
  stem: gait_m1_00_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h -0.10 m
  cost:
    total: 4542.106966176863
    torque: 4393.124502327817
    posture: 148.98246384904655
  solve_time_s: 21.50761652700021
  iterations: 20
  sha256:
    gait_m1_00_vy_m0_10_h_m0_10.yaml: 7936d603c9bea0c0e1139540af271b73eb1750e5e20a57fdb914e0b5ba824653
    gait_m1_00_vy_m0_10_h_m0_10.npz: b598df8a1d8ca40dda8d2cc81ceed9f687641be453c39e2299b22ee6c131015e
    gait_m1_00_vy_m0_10_h_m0_10_fit.npz: a729783a3a2f5621df920cd73b54b0f0f26a25eae123fa97941bfea26f44ab98
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:29666
- speed_mps: -0.8
  problem_key: fc174feaf4e299af
  stem: gait_m0_80_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h -0.10 m
  cost:
    total: 4402.136325442712
    torque: 4255.8895148361
    posture: 146.24681060661254
  solve_time_s: 12.783518392003316
  iterations: 11
  sha256:
    gait_m0_80_vy_m0_10_h_m0_10.yaml: 9b6c7ed578b4c2b92cda49fa6243c08f594d5a730b51910de32ba997b82639dd
    gait_m0_80_vy_m0_10_h_m0_10.npz: 1d520899d813f0bf399f8b11d553c5313d7dc25a374c36f1a3ff340b0c4f47d2
    gait_m0_80_vy_m0_10_h_m0_10_fit.npz: 0fde5d1449eecc53259c8425f549c67e984427abd1ec2f3fad4dc9ffbe0d0835
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:29666
- speed_mps: -0.6
  problem_key: c23daf9ef25c0d07
  stem: gait_m0_60_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h -0.10 m
  cost:
    total: 4310.960372779042
    torque: 4167.862358303244
    posture: 143.09801447579736
  solve_time_s: 7.54916403000243
  iterations: 12
  sha256:
    gait_m0_60_vy_m0_10_h_m0_10.yaml: f5ab88d7d4689fc7a22b9ba4cee0fc7f34384b720cd4865997918675285103d1
    gait_m0_60_vy_m0_10_h_m0_10.npz: c872f4cd333ef43d9a8bb7d777fce128fd3d7c87c73c3cf152bec51018e7a364
    gait_m0_60_vy_m0_10_h_m0_10_fit.npz: c09ce38f7837a14e8deecb81a0ada1e50a7123abb8d67a5d461763ad129ef58c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:29666
- speed_mps: -0.4
  problem_key: 52f49666b8a9947d
  stem: gait_m0_40_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h -0.10 m
  cost:
    total: 4264.947886697416
    torque: 4149.138047405883
    posture: 115.80983929153258
  solve_time_s: 8.254768280996359
  iterations: 18
  sha256:
    gait_m0_40_vy_m0_10_h_m0_10.yaml: eaa121a82462972b8e4db3a18d384ac01249ac560f535adee3a95d545fe5c22d
    gait_m0_40_vy_m0_10_h_m0_10.npz: 12f5c3b2e91f60cfc1d4dd5903f462e1f32482cddc1027e8d189ad2d295f0cdb
    gait_m0_40_vy_m0_10_h_m0_10_fit.npz: a19c370e6f841685b224465819772d7a43c4f9e7b831935261428ed23066980c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: -0.2
  problem_key: ba4d678872707016
  stem: gait_m0_20_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h -0.10 m
  cost:
    total: 4304.063267936517
    torque: 4226.369605374168
    posture: 77.69366256234937
  solve_time_s: 9.929029058999731
  iterations: 10
  sha256:
    gait_m0_20_vy_m0_10_h_m0_10.yaml: d40bd8864808b76a229f661e6570aacbd720e3da729783627c5efee6fe3a390d
    gait_m0_20_vy_m0_10_h_m0_10.npz: 2b3203ef1eb43fa77988fd4e85095a006eeec0ffc884a05bdef89f157d83359d
    gait_m0_20_vy_m0_10_h_m0_10_fit.npz: 3db611021eb5b13d339c44c3908709de90db64b0d7277efe3c0b4a7fda831949
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.0
  problem_key: ca5b05806825fc63
  stem: gait_p0_00_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h -0.10 m
  cost:
    total: 4341.435473476016
    torque: 4268.608907413366
    posture: 72.82656606264982
  solve_time_s: 17.549049516004743
  iterations: 18
  sha256:
    gait_p0_00_vy_m0_10_h_m0_10.yaml: 302ce9a729dd8fbd36b5572dbd3a352ede439adad92ee9c21c1b0c7ec57c7709
    gait_p0_00_vy_m0_10_h_m0_10.npz: 4ed5583da9a16eca8abca4e0302b05289c66f5eb4faf3735f4bff58b94db17bb
    gait_p0_00_vy_m0_10_h_m0_10_fit.npz: 0e3eb487e5b7fe79cbea680147fa20895fd31bb3e439a5c2bc27bd0b3fe17fcd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.2
  problem_key: 68b80e5e1efeecb1
  stem: gait_p0_20_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h -0.10 m
  cost:
    total: 4360.191742873575
    torque: 4282.200967378503
    posture: 77.99077549507251
  solve_time_s: 2.683501179999439
  iterations: 11
  sha256:
    gait_p0_20_vy_m0_10_h_m0_10.yaml: a0fa63bfad83315205efe3446f779ba68b94c4a1a45f7192974fc622a3f30a2a
    gait_p0_20_vy_m0_10_h_m0_10.npz: c3caf642e49cf829295609e4d3570305615c6fa18a8817a1961d6e7dd38bdf58
    gait_p0_20_vy_m0_10_h_m0_10_fit.npz: fc07329a3c4f0175085f860f6eb86af3a435ecb86e7c6d8a44886dd5e56d642f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.4
  problem_key: 4ecff471691a9118
  stem: gait_p0_40_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h -0.10 m
  cost:
    total: 4376.696783922893
    torque: 4262.104717071996
    posture: 114.59206685089706
  solve_time_s: 8.2259181279951
  iterations: 13
  sha256:
    gait_p0_40_vy_m0_10_h_m0_10.yaml: 0f6765dd5a097d5cfcba10f06f7d63a47a7951e32455d0ab6e082bae935b6e49
    gait_p0_40_vy_m0_10_h_m0_10.npz: f1b67edf8f7e931a2d39791c03eef04205927910309b971a935c07126e49c730
    gait_p0_40_vy_m0_10_h_m0_10_fit.npz: c8c7109969bb05660dda22f32f9bdc294abf6234fc8d47c0264b0733dc217ceb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.6
  problem_key: f83d7cbcb6fd3d01
  stem: gait_p0_60_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h -0.10 m
  cost:
    total: 4477.3711773527475
    torque: 4339.8193409726055
    posture: 137.55183638014213
  solve_time_s: 10.342254036993836
  iterations: 11
  sha256:
    gait_p0_60_vy_m0_10_h_m0_10.yaml: 5c5d8687d43ed41740a9bc46947e84dbfd9cdb3b6f3766253b56c0fb5e313535
    gait_p0_60_vy_m0_10_h_m0_10.npz: b26c1b84d8fead5805bc6ec40dd939cc057d6a004330c24009a57881c3b5b20d
    gait_p0_60_vy_m0_10_h_m0_10_fit.npz: fd33c93a697e534f1a92ff7c04977e77fcef5502e7e7ae6ddb7addaf45f8994a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 0.8
  problem_key: 96b567010158800b
  stem: gait_p0_80_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h -0.10 m
  cost:
    total: 4615.82916428037
    torque: 4475.742746933825
    posture: 140.08641734654407
  solve_time_s: 7.317754580995825
  iterations: 10
  sha256:
    gait_p0_80_vy_m0_10_h_m0_10.yaml: d0897c25e4f0c7cb95bf4d00552d14403ba5e4871d37ebf8a63e7781d455c3ba
    gait_p0_80_vy_m0_10_h_m0_10.npz: 14e101853ce7bce68db14540e309c10cfb4f1575f7d13d8e4f35c5cfda219d59
    gait_p0_80_vy_m0_10_h_m0_10_fit.npz: ecbe918c5e8029c0df3db56f1a80a95c23f0f20ebb0cf549226fcfd50fc5d727
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: 1.0
  problem_key: 9103c8a4b456a18f
  stem: gait_p1_00_vy_m0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h -0.10 m
  cost:
    total: 4784.47164910969
    torque: 4642.7851154675955
    posture: 141.68653364209325
  solve_time_s: 9.656340304005425
  iterations: 10
  sha256:
    gait_p1_00_vy_m0_10_h_m0_10.yaml: 987f34efec9c0c1de5461d9236675147df6a66d1d97cec7417e0654c4a99a691
    gait_p1_00_vy_m0_10_h_m0_10.npz: 4f45341fc67de97c7ef1aa22c6b6f3152026595275feeaec2e4b3ff5f28e258f
    gait_p1_00_vy_m0_10_h_m0_10_fit.npz: 8a7222e8e922061c076ed83ec767499e80a226e1f98a191faaae320ce53b787b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.1
    step_height_m: -0.1
  worker: vm:2241
- speed_mps: -1.0
  problem_key: 1cc51f648d1041d3
  stem: gait_m1_00_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h -0.05 m
  cost:
    total: 4279.811031045683
    torque: 4138.343084563463
    posture: 141.46794648222098
  solve_time_s: 5.045970577004482
  iterations: 15
  sha256:
    gait_m1_00_vy_m0_10_h_m0_05.yaml: 9351fc328137979967a635a7453afedb16e607b15abaa4fb655f60fecb8e36b4
    gait_m1_00_vy_m0_10_h_m0_05.npz: f973cffb9073e9a487b85161480718bf7f374cc1e4fe529b2c2f04736153cf86
    gait_m1_00_vy_m0_10_h_m0_05_fit.npz: 45a1b5bce8f78e7f66adc31c1268c2d3853d5e8da8759fab9724596a691f4709
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:29666
- speed_mps: -0.8
  problem_key: 3f762be5e67e6ea4
  stem: gait_m0_80_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h -0.05 m
  cost:
    total: 4134.953749923957
    torque: 3995.8053094642137
    posture: 139.14844045974309
  solve_time_s: 7.4246447770055966
  iterations: 12
  sha256:
    gait_m0_80_vy_m0_10_h_m0_05.yaml: c23001a19a2b8c53df40fdafd9a9483266ed67ce73a070ae55f3d58f7a83ec00
    gait_m0_80_vy_m0_10_h_m0_05.npz: c1045c5536c488d07445ce9cc8779f1868e51ff6b68fd28fc314557830e76d1e
    gait_m0_80_vy_m0_10_h_m0_05_fit.npz: cf73d1eb26a7ef2618d5b445c5cea21951de9e9cf9235ac40daea656235381e2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:29666
- speed_mps: -0.6
  problem_key: 5f3dc3d2d2a5e395
  stem: gait_m0_60_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h -0.05 m
  cost:
    total: 4037.57834948397
    torque: 3901.113024619908
    posture: 136.46532486406193
  solve_time_s: 8.592557089003094
  iterations: 14
  sha256:
    gait_m0_60_vy_m0_10_h_m0_05.yaml: 15a4ca6ed7b5708b7fad2a337cbd7583c12741363c8134ee323716e0ea95c63a
    gait_m0_60_vy_m0_10_h_m0_05.npz: 57d38416ceb4651b7263b7716a115e2152eef3997c0b4541fe486fe8f998d9c8
    gait_m0_60_vy_m0_10_h_m0_05_fit.npz: 5a92719c7f80954646456c263f99c0771b033b7279650bb11929dfb2ebc07b24
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:29666
- speed_mps: -0.4
  problem_key: 29c5485867df0c2b
  stem: gait_m0_40_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h -0.05 m
  cost:
    total: 3985.620318212951
    torque: 3875.1621639920063
    posture: 110.45815422094496
  solve_time_s: 7.056265228995471
  iterations: 15
  sha256:
    gait_m0_40_vy_m0_10_h_m0_05.yaml: adfb6574891ff0e8ae8515f0707eafc742b29842d5089708b37838cbfcb7e0dd
    gait_m0_40_vy_m0_10_h_m0_05.npz: e803007a386b4ab3ca3d4c1df6c45dcd09721d5e706199f3a720e5b6625c1db6
    gait_m0_40_vy_m0_10_h_m0_05_fit.npz: cee9ceae791f4da98da96cbabd28287259a861fb4a385ca7231b4d3120b8a129
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: -0.2
  problem_key: f31e641c7c8f12f6
  stem: gait_m0_20_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h -0.05 m
  cost:
    total: 4019.2128108580823
    torque: 3945.1906844905284
    posture: 74.02212636755414
  solve_time_s: 8.294554081003298
  iterations: 10
  sha256:
    gait_m0_20_vy_m0_10_h_m0_05.yaml: b301ca68fe291f6ac1c215558fc6a3b918632adf941ac7e216b9f05a6a418e74
    gait_m0_20_vy_m0_10_h_m0_05.npz: 887d8590d0b621b59b0045a122faaf66b7a27473688acbf8d12b30d4ae5dc135
    gait_m0_20_vy_m0_10_h_m0_05_fit.npz: 4f33659ab94e338cfcb5019ae8b5f33952409c4fbf19457cbcc85042b240ad8e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.0
  problem_key: 80b7a20885b8842d
  stem: gait_p0_00_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h -0.05 m
  cost:
    total: 4051.455801169604
    torque: 3981.705197924395
    posture: 69.75060324520845
  solve_time_s: 6.461410167001304
  iterations: 10
  sha256:
    gait_p0_00_vy_m0_10_h_m0_05.yaml: 2c70b32354990dab791f6abe44b4bfc684d58e30bc1dd2d8855ca9f21918279e
    gait_p0_00_vy_m0_10_h_m0_05.npz: 2858c8b65c1094ddaa8e50d2f78a90036b892c2aa719809dbceafa276d99d526
    gait_p0_00_vy_m0_10_h_m0_05_fit.npz: 528fad9a406d6ed795f23b7217fe1b272b9203cbafb2c9d9137487039683bdad
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.2
  problem_key: a643eab5821e4778
  stem: gait_p0_20_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h -0.05 m
  cost:
    total: 4065.817106461853
    torque: 3990.4604904021608
    posture: 75.35661605969224
  solve_time_s: 5.218375533004291
  iterations: 11
  sha256:
    gait_p0_20_vy_m0_10_h_m0_05.yaml: 7f86206f5055e04b0dbcb8656f0d3fb663b98507270afcd0b1fc5c2691a73d56
    gait_p0_20_vy_m0_10_h_m0_05.npz: c0d2b0fd6a6e3a01da6ad0dfd9092531385ec0f4c305cde4ed9edd033b6170d9
    gait_p0_20_vy_m0_10_h_m0_05_fit.npz: 9baa2226e9346bf37a6128cffb31d4d61d8eaf7229d83fbe059073a21d74b052
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.4
  problem_key: c51dc50c5ec60be9
  stem: gait_p0_40_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h -0.05 m
  cost:
    total: 4077.6662022103947
    torque: 3965.8832728349107
    posture: 111.78292937548443
  solve_time_s: 11.439845975000935
  iterations: 15
  sha256:
    gait_p0_40_vy_m0_10_h_m0_05.yaml: c1da92b95cee30c9019b1917f978b0213c4c2c8dd317f2c6be1792886c0e0de7
    gait_p0_40_vy_m0_10_h_m0_05.npz: 376e24bda76855b382d3c195b2bba8a5daf97445db6f60808eba4d58aa2fe321
    gait_p0_40_vy_m0_10_h_m0_05_fit.npz: 39c013f0275fb7a78556e42c9b4e1779ea36399babf7fe4522d088f9ccddb5eb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.6
  problem_key: 92bf65de78bd6252
  stem: gait_p0_60_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h -0.05 m
  cost:
    total: 4174.594988302588
    torque: 4038.8166363119562
    posture: 135.77835199063108
  solve_time_s: 2.635829899001692
  iterations: 11
  sha256:
    gait_p0_60_vy_m0_10_h_m0_05.yaml: 675f594ec1dc7ff6d5a3074ffd6a6dd624132660a671f72290b5ae506455bfcc
    gait_p0_60_vy_m0_10_h_m0_05.npz: e91b0ce3629ba00b04285bbe2db3850b16e3802a2175c8ed41ba29ab1af8b286
    gait_p0_60_vy_m0_10_h_m0_05_fit.npz: 0e67478b49173a3c4d693ed65181aaf664530d0f27bd8559ed2b8bda53d98a90
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 0.8
  problem_key: 8fd527a4528975eb
  stem: gait_p0_80_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h -0.05 m
  cost:
    total: 4310.905652606265
    torque: 4171.890254722073
    posture: 139.01539788419154
  solve_time_s: 8.637091928998416
  iterations: 10
  sha256:
    gait_p0_80_vy_m0_10_h_m0_05.yaml: f465853ea01118a6828a5b0f367ff601413936d662a7f16cfbedb3f31d50066f
    gait_p0_80_vy_m0_10_h_m0_05.npz: 31a8a1a6e8330ab7076d5cb11dc0fc2176d8f591bfd3a4d2178abfaa68eed628
    gait_p0_80_vy_m0_10_h_m0_05_fit.npz: 2c6964098d96e57686e2a338a82f62936dbae5496bb65d62c76664689001aa44
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: 1.0
  problem_key: add9872db1a08814
  stem: gait_p1_00_vy_m0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h -0.05 m
  cost:
    total: 4478.445982509041
    torque: 4337.358736222455
    posture: 141.08724628658547
  solve_time_s: 4.963794922005036
  iterations: 10
  sha256:
    gait_p1_00_vy_m0_10_h_m0_05.yaml: f84567475dc3e3daeb36bc703ff5efa1b1155f50243c4f56a012fabc9565a4bf
    gait_p1_00_vy_m0_10_h_m0_05.npz: 78c0d8741150dd553b7a775a889459ee38d00c677d62b586a209a735fb631c8c
    gait_p1_00_vy_m0_10_h_m0_05_fit.npz: 0e00b6f423c91fcf357c3b2887b367375b6e6ab12560e000631a765f885c5f4d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.1
    step_height_m: -0.05
  worker: vm:2241
- speed_mps: -1.0
  problem_key: 709a304ba747a4aa
  stem: gait_m1_00_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s
  cost:
    total: 4046.272667713135
    torque: 3910.87236046835
    posture: 135.40030724478453
  solve_time_s: 9.061275298998225
  iterations: 13
  sha256:
    gait_m1_00_vy_m0_10.yaml: 432d7bed63896984f69b174fc45faa61ff27facc2ffbe6520e76cf4c605d97e0
    gait_m1_00_vy_m0_10.npz: a70ef81d0230303613bb36722133b22d424adf0e95792e9c738ec18f01427904
    gait_m1_00_vy_m0_10_fit.npz: 48ffdae72c357f1dac273e4e646f3b0215f15dd1078c9211c41d76a118e1cdc8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:29666
- speed_mps: -0.8
  problem_key: c295b21718baa561
  stem: gait_m0_80_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 3884.6218963815627
    torque: 3749.372425489237
    posture: 135.24947089232603
  solve_time_s: 16.275932513999578
  iterations: 17
  sha256:
    gait_m0_80_vy_m0_10.yaml: c4b6f68795330d5250149a646cdcede5110c851093609f68ac7a6c65cd65f08e
    gait_m0_80_vy_m0_10.npz: ab2d00217ee315c709c9715c9891abee205e135048788d2c461f00d8761a94fa
    gait_m0_80_vy_m0_10_fit.npz: b9a306953e57ea5825f977d1bbc104855a813757f48eb909be96cd25d3c5e2e3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:29666
- speed_mps: -0.6
  problem_key: 64c238f483e337b5
  stem: gait_m0_60_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 3768.207385484475
    torque: 3635.621578776705
    posture: 132.5858067077698
  solve_time_s: 5.595036311002332
  iterations: 14
  sha256:
    gait_m0_60_vy_m0_10.yaml: ef5bc7f390bed093c18d161ad7f2b2a6e1b5329cb144b90607eca4edf4755ffa
    gait_m0_60_vy_m0_10.npz: 5abce9866b66e78b49a0b475fc1e7d7b71f99f33192dccc9b312d88b8607618f
    gait_m0_60_vy_m0_10_fit.npz: 8e69367e9e1fec6e9ace65939eebb6e3165c9659179d5da5a6807bb0eb70be88
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:29666
- speed_mps: -0.4
  problem_key: 07c18d88abcf9c9d
  stem: gait_m0_40_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 3704.6664750057153
    torque: 3600.9977783185077
    posture: 103.66869668720773
  solve_time_s: 15.845572372003517
  iterations: 23
  sha256:
    gait_m0_40_vy_m0_10.yaml: 7c035e85c04415f5db88933200438f47f3396c5af28728e3d57077df8a747174
    gait_m0_40_vy_m0_10.npz: 00f73eac46736a93c8f860f52d4a9838821dc8d21c5b2c7778a5aa6921f34575
    gait_m0_40_vy_m0_10_fit.npz: 7d4fa5fbf7b997ebf0f3c0969196b04e5ef0865c58f07fc5426c57ef0ca8eb10
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: -0.2
  problem_key: 23aacfd7781e07dc
  stem: gait_m0_20_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 3732.110963395905
    torque: 3666.357298305941
    posture: 65.75366508996399
  solve_time_s: 8.491344349997235
  iterations: 17
  sha256:
    gait_m0_20_vy_m0_10.yaml: 102f5e189e485c1a86bd2e2accf5e7876ad9d711e8eb0b046625c46a6e4278d9
    gait_m0_20_vy_m0_10.npz: 72d12b336968358a856a2220d5f08290381ea515f45d383a3ec53455a8d943b9
    gait_m0_20_vy_m0_10_fit.npz: f695fd49608899b9b44c31ab76340a8222375e4348471b11a61328627f9d8822
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.0
  problem_key: 4ba71ed414bb78c9
  stem: gait_p0_00_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3757.886204578128
    torque: 3697.294231085585
    posture: 60.59197349254309
  solve_time_s: 5.855459327001881
  iterations: 13
  sha256:
    gait_p0_00_vy_m0_10.yaml: 93fb527c3093a8e7a8ac4ed6572ed79adf0b1070becdd4e170f51b80effa2aaf
    gait_p0_00_vy_m0_10.npz: 26f33c4177cf32605fc25f69dafcd3b0d619d9bc428c0d37f371441458616509
    gait_p0_00_vy_m0_10_fit.npz: 1e13dd0bbd548ea12e9120cedf434a7bc53bbfe457090079f756e92c1ba250d0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.2
  problem_key: d21df2a80ac7ef22
  stem: gait_p0_20_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 3763.3801157178495
    torque: 3697.5039690560225
    posture: 65.8761466618273
  solve_time_s: 9.999036516994238
  iterations: 13
  sha256:
    gait_p0_20_vy_m0_10.yaml: 762457302edbb15e8c75382f674ac724146018d032e9692e1cf51015612f54d0
    gait_p0_20_vy_m0_10.npz: e31dadd22ebd9e2e963626e6fc51bfef738f9ec3d6ef67a8cd3ab6e301f555a7
    gait_p0_20_vy_m0_10_fit.npz: 28ba5fe1ada09bb500e88f2684d57d6ddd5af5347c927f13143a9355e80dacc5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.4
  problem_key: 7915111ea09ea1bf
  stem: gait_p0_40_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 3765.107731851278
    torque: 3663.073216030774
    posture: 102.0345158205038
  solve_time_s: 11.18903128200327
  iterations: 15
  sha256:
    gait_p0_40_vy_m0_10.yaml: ab550cd7657d128a18caa6aa1b5b8f28043ede876804b01f61932d055bf56923
    gait_p0_40_vy_m0_10.npz: 3f4b3ead4a8c4d1d7f82a782bed4a79a3246fdee766803fe018d97f9e8d15bb8
    gait_p0_40_vy_m0_10_fit.npz: f557f1cf7a3d3bf8f567f561013801b55f3f14042f4ef3bf30ba258d19f870b5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.6
  problem_key: aaf4f25223187e46
  stem: gait_p0_60_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 3861.0198185083145
    torque: 3731.4302913148686
    posture: 129.5895271934463
  solve_time_s: 10.907516207000299
  iterations: 14
  sha256:
    gait_p0_60_vy_m0_10.yaml: 9ee4fd9fe0988dd7f63d703baf062907a6df3814302cc6195062331c76abbe32
    gait_p0_60_vy_m0_10.npz: 5cfd97ec8c42c5266be77571f79c60d41f306c744c4a091f606973ed3379b654
    gait_p0_60_vy_m0_10_fit.npz: f0801133ed0a2313080c2266f8fd50a16b24defbda80612ba52219d43240cfe1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 0.8
  problem_key: 08443bffa69b581d
  stem: gait_p0_80_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 4010.4829401837524
    torque: 3876.5064498342363
    posture: 133.9764903495157
  solve_time_s: 8.181729417003226
  iterations: 10
  sha256:
    gait_p0_80_vy_m0_10.yaml: 51f3de0f19a21b5695258b299da278371430171ef389f540dc0baa31f1c43db8
    gait_p0_80_vy_m0_10.npz: 8ec801ec6d38e974cae99422b6721c36327fdcb40f5714446f1def5051888696
    gait_p0_80_vy_m0_10_fit.npz: f58c85f93dbb89b7983c97a887d605ed3c00c6777f42c8d5c39de5d1913b6f9c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: 1.0
  problem_key: b6baab370cf95c60
  stem: gait_p1_00_vy_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s
  cost:
    total: 4199.586550105131
    torque: 4061.274892417475
    posture: 138.31165768765666
  solve_time_s: 9.39713472600124
  iterations: 10
  sha256:
    gait_p1_00_vy_m0_10.yaml: e99ea5ed1dfe8f0b7d64c89d8b605a203cd39b2c4a62ec093d91431f54a5a45e
    gait_p1_00_vy_m0_10.npz: fabc33b33159cf0b63beb491da2f7679fe4ce92b04f7f178b289d9de1e8a0d4a
    gait_p1_00_vy_m0_10_fit.npz: 13b51c8fffea597a72dd8e9e58976dd8427abc7b2e209b632437a1da8d75b986
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.1
    step_height_m: 0.0
  worker: vm:2241
- speed_mps: -1.0
  problem_key: 5925bc251a492e17
  stem: gait_m1_00_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h +0.05 m
  cost:
    total: 4488.943906390066
    torque: 4353.844836727763
    posture: 135.0990696623029
  solve_time_s: 16.394368711000425
  iterations: 40
  sha256:
    gait_m1_00_vy_m0_10_h_p0_05.yaml: 940c93b94fe3c708e5fa3a8d836bc58a9d57321f9021dad545ab23c531232d7b
    gait_m1_00_vy_m0_10_h_p0_05.npz: 721ba47bf60af12662af3f004dceceb5132b649fd3e062dd25936b4b143b799c
    gait_m1_00_vy_m0_10_h_p0_05_fit.npz: ade1d8f1a829aed720dd30ae7424aa760893b516965899e99db1ef95046df96b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: -0.8
  problem_key: a6b62707c962d289
  stem: gait_m0_80_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h +0.05 m
  cost:
    total: 4332.4375048717275
    torque: 4197.411975547676
    posture: 135.02552932405172
  solve_time_s: 32.12234408700169
  iterations: 30
  sha256:
    gait_m0_80_vy_m0_10_h_p0_05.yaml: a0d25d60134b7f389bd370b92eabda2c765c8a35da9458c6035068ad48ea0f70
    gait_m0_80_vy_m0_10_h_p0_05.npz: ab6f0b0d3140d22daa0b1409df82c5ac12a642de8b62479f5292612cab843373
    gait_m0_80_vy_m0_10_h_p0_05_fit.npz: d00f42ddf37c3d10407f14880a0d327bd0882ed5724c94696442cf7b9a928dbe
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: -0.6
  problem_key: f86dd8aac3a21af4
  stem: gait_m0_60_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h +0.05 m
  cost:
    total: 4219.37297317985
    torque: 4086.1809711444557
    posture: 133.19200203539378
  solve_time_s: 7.073092364997137
  iterations: 12
  sha256:
    gait_m0_60_vy_m0_10_h_p0_05.yaml: 74d32c4ccda32edb085b9eba142357c675f284317fa91ce5219d49ef7925e78f
    gait_m0_60_vy_m0_10_h_p0_05.npz: a9542d22668dd2a3f81aff11ea98423326d7f2f1392078250cff6152ee71cafd
    gait_m0_60_vy_m0_10_h_p0_05_fit.npz: 4b0039ec3449c43ab1183fb690ae0b9bc09754324a5a0d89172bd389ab26c4a7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: -0.4
  problem_key: 1903517e4fad6522
  stem: gait_m0_40_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h +0.05 m
  cost:
    total: 4150.785373460766
    torque: 4039.086598529484
    posture: 111.69877493128175
  solve_time_s: 8.81733162800083
  iterations: 16
  sha256:
    gait_m0_40_vy_m0_10_h_p0_05.yaml: 8473cfc13a1175a010deb9f201a037f489b61c9ee476d36322962e08c1d17068
    gait_m0_40_vy_m0_10_h_p0_05.npz: 55d26d568d73dd6f78714609f2e7ff02716d945509e23aaed88c9313cd2bd10f
    gait_m0_40_vy_m0_10_h_p0_05_fit.npz: 5ffc4bf19319bb52f14eb6f6e2fbad89e3d28be061f440ce70dad80b4f243555
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: -0.2
  problem_key: 4394f6b6c110d948
  stem: gait_m0_20_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h +0.05 m
  cost:
    total: 4165.973327416274
    torque: 4091.07501363577
    posture: 74.898313780504
  solve_time_s: 7.260505824000575
  iterations: 12
  sha256:
    gait_m0_20_vy_m0_10_h_p0_05.yaml: 35302393d06d2eb90d0d7de5fc76714d638e59ee87f8f1f42032070f5b8b0332
    gait_m0_20_vy_m0_10_h_p0_05.npz: 486c77549ccdb267a80a96aefc0703fcc70c49a2fb17dac265737d1f4a4d91cd
    gait_m0_20_vy_m0_10_h_p0_05_fit.npz: 371463375611710296739cfac43a6eff8cb1ed37bf5c1a0a7097c142e67217d7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.0
  problem_key: 8aaa4786bdaa53fb
  stem: gait_p0_00_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h +0.05 m
  cost:
    total: 4186.90740635148
    torque: 4117.255113477038
    posture: 69.65229287444112
  solve_time_s: 2.1726948499999708
  iterations: 9
  sha256:
    gait_p0_00_vy_m0_10_h_p0_05.yaml: b4cf0bdcc0bc02e69b4b01cd78a7363d29fef1880993a72c8f8b8ca6af0e594c
    gait_p0_00_vy_m0_10_h_p0_05.npz: 11ea2ccff541dd34efe54ba8df6631580d2890b2863d8e38d3b217768883a6c8
    gait_p0_00_vy_m0_10_h_p0_05_fit.npz: 5e2a89159a5f581fecb38aba5ea9d09e0fcb5a18c4d8e2894a294c190075ff42
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.2
  problem_key: 299259817edbb607
  stem: gait_p0_20_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h +0.05 m
  cost:
    total: 4194.686806652544
    torque: 4119.872040556118
    posture: 74.81476609642601
  solve_time_s: 4.725411118997727
  iterations: 10
  sha256:
    gait_p0_20_vy_m0_10_h_p0_05.yaml: 6bf4c13c65e1f21dca6fce03cab7290df03b71f1eea6957e9e9ed62b97c1db94
    gait_p0_20_vy_m0_10_h_p0_05.npz: 3181ae905c01683a42cfcf1b2f3f509859c81506c31fd97de13b1cd1c1b809a7
    gait_p0_20_vy_m0_10_h_p0_05_fit.npz: 4aac741156c4408573d57eb46fc0ec81d9cc687ed1c13f2293e9dff2e974873e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.4
  problem_key: c1296dbe2ddebcca
  stem: gait_p0_40_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h +0.05 m
  cost:
    total: 4205.761825664941
    torque: 4093.869659838399
    posture: 111.89216582654196
  solve_time_s: 13.483086283005832
  iterations: 16
  sha256:
    gait_p0_40_vy_m0_10_h_p0_05.yaml: e33d720aa1b9f789c0a379a06a5be992d8e891f8dfe7dc6aaecdb23130a95afc
    gait_p0_40_vy_m0_10_h_p0_05.npz: 83628a40e40d7ece1092e353597040ce960a25e09391d4d6424b676228a47393
    gait_p0_40_vy_m0_10_h_p0_05_fit.npz: ecdfba2e18ab3c2a5e27a4cde6a5ff2ef312586fe16359e3c38a20886b31c232
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.6
  problem_key: 686e9555c48708bc
  stem: gait_p0_60_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h +0.05 m
  cost:
    total: 4303.979185541309
    torque: 4168.361784563059
    posture: 135.61740097825003
  solve_time_s: 8.806805315005477
  iterations: 11
  sha256:
    gait_p0_60_vy_m0_10_h_p0_05.yaml: a22a28dafac724c105af8d34b2dd308e053f5f881ed0115f25f208af4aa29e80
    gait_p0_60_vy_m0_10_h_p0_05.npz: 77ba253bfa2efdb8469b9b03520c23139dd12ad27a5c5da23f485420db959491
    gait_p0_60_vy_m0_10_h_p0_05_fit.npz: 03d99275be4c3d67ee8ce4c0ce50d2ce96b2cedb940c962048dde85f33548475
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 0.8
  problem_key: c87efcce1dae78e1
  stem: gait_p0_80_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h +0.05 m
  cost:
    total: 4448.01060897987
    torque: 4307.312162269367
    posture: 140.69844671050328
  solve_time_s: 3.463840929995058
  iterations: 14
  sha256:
    gait_p0_80_vy_m0_10_h_p0_05.yaml: 16f1b45c9848f7f52099a96d18ea7fe1a21fbb531139ceeadcc64f2a5d1c4631
    gait_p0_80_vy_m0_10_h_p0_05.npz: c3f50986b848a7b0967343d2a6328a25e1a2d0633b7e0f244ed09f7c365cd342
    gait_p0_80_vy_m0_10_h_p0_05_fit.npz: 6ce04ae31dd28da50341d8f7c2a347ada74654ec8c0141d0afc3169e70c45b83
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: 1.0
  problem_key: 3a48890345762238
  stem: gait_p1_00_vy_m0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h +0.05 m
  cost:
    total: 4631.170108812825
    torque: 4485.551235921665
    posture: 145.61887289116106
  solve_time_s: 3.9608010520023527
  iterations: 10
  sha256:
    gait_p1_00_vy_m0_10_h_p0_05.yaml: 87ede4b988a32e723a3c60c543446e7678aa1211a5a5b347c65dd8ce5cc57c6f
    gait_p1_00_vy_m0_10_h_p0_05.npz: eea1d2d377bb879f71babb5f84ae09ac01a062c12ab8f34088efa8825aabf03d
    gait_p1_00_vy_m0_10_h_p0_05_fit.npz: 27c733e215a370bd31d74867fe2b208fe8caaaee98d4c9e52b703f0c18782795
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.1
    step_height_m: 0.05
  worker: vm:2241
- speed_mps: -1.0
  problem_key: 772c5a8abd0e5c77
  stem: gait_m1_00_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h +0.10 m
  cost:
    total: 4912.144481695108
    torque: 4777.70523476513
    posture: 134.43924692997751
  solve_time_s: 30.61947282300389
  iterations: 45
  sha256:
    gait_m1_00_vy_m0_10_h_p0_10.yaml: 6d3f2e94356f8abaa16072d77a523b0a42798aeb65daf25c9334e73139ec09ef
    gait_m1_00_vy_m0_10_h_p0_10.npz: c787ae54b5cb908852796e5caebc3e53862f3c6bb8f40da25838746073b03aa8
    gait_m1_00_vy_m0_10_h_p0_10_fit.npz: cc17ff231937ba66ac07007fe0c076901f10217d90564ebc2b0f0e5591f7cb8b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: -0.8
  problem_key: 7c477145c2af0ac1
  stem: gait_m0_80_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h +0.10 m
  cost:
    total: 4760.324311984954
    torque: 4626.3369841909125
    posture: 133.98732779404133
  solve_time_s: 10.683759130995895
  iterations: 11
  sha256:
    gait_m0_80_vy_m0_10_h_p0_10.yaml: 87202245ce4f81773251d4257b258aaafa6f529da95e7d55d27ee0aa8afd0785
    gait_m0_80_vy_m0_10_h_p0_10.npz: 9802dff60c76fa03d4c9377f0b0ff4adf1dc6f0fb1a5cd2f51395f190d2267ee
    gait_m0_80_vy_m0_10_h_p0_10_fit.npz: 9b5f3732d485240d4ea9a549145851f6333ac495ec30d28c502d8ec863961d31
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: -0.6
  problem_key: d7f75d7721ba8c58
  stem: gait_m0_60_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h +0.10 m
  cost:
    total: 4649.382416995248
    torque: 4516.010519457688
    posture: 133.3718975375594
  solve_time_s: 11.086213759997918
  iterations: 13
  sha256:
    gait_m0_60_vy_m0_10_h_p0_10.yaml: be05b0d0ad289463b8ced5d89b594b69ed87e72b448fa94e34ba459745eb6ea5
    gait_m0_60_vy_m0_10_h_p0_10.npz: f363d93d5355b8758bb938fbb1a67a451042217879ba3913086ba3fbd68e445c
    gait_m0_60_vy_m0_10_h_p0_10_fit.npz: a8a559976670c8b5b9c809cb2a170a49b2496bff65e790a07dbdfa6c9bd04b17
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: -0.4
  problem_key: 3591fa5f56b7a292
  stem: gait_m0_40_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h +0.10 m
  cost:
    total: 4583.37326129314
    torque: 4468.9158849629075
    posture: 114.45737633023239
  solve_time_s: 18.23677642399707
  iterations: 23
  sha256:
    gait_m0_40_vy_m0_10_h_p0_10.yaml: c9079762e22e12e39831ca372a8cb0b72cd54c8df360a4a8791546e67c484a8b
    gait_m0_40_vy_m0_10_h_p0_10.npz: 34d079b326fa28f1467df8d541bd23b8fb622c1841f42a1d5d9c4a8e18348718
    gait_m0_40_vy_m0_10_h_p0_10_fit.npz: 6f3f5a50e59112775dd938b9c794ec3c2800660fcd794c9c3af764ef30eb6d57
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: -0.2
  problem_key: 92e49013030f1028
  stem: gait_m0_20_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h +0.10 m
  cost:
    total: 4594.472826682233
    torque: 4515.813363587693
    posture: 78.65946309454019
  solve_time_s: 6.685120604997792
  iterations: 12
  sha256:
    gait_m0_20_vy_m0_10_h_p0_10.yaml: 6c6cec941a30a3b79ac27d7c4e62aaf17cf9703d12e08be562762778d449c2f0
    gait_m0_20_vy_m0_10_h_p0_10.npz: 87d03d571b159b3fa49d154b50080018b5b70f3425ece894441422eee6cc99b7
    gait_m0_20_vy_m0_10_h_p0_10_fit.npz: 4be6e350448422b4da53583b8e2cb4ddacde513cd134ff01eef493187552f510
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.0
  problem_key: 8cd421047440b221
  stem: gait_p0_00_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h +0.10 m
  cost:
    total: 4615.775364663366
    torque: 4542.096860732548
    posture: 73.6785039308188
  solve_time_s: 45.22133431400289
  iterations: 87
  sha256:
    gait_p0_00_vy_m0_10_h_p0_10.yaml: 84cd13c46c69d91f1c76c91ef59e3208d2cbb83c7e1412157de1d335460a6276
    gait_p0_00_vy_m0_10_h_p0_10.npz: a1e3bf1144c4ac36a0b647cdfb019964f9222a49219f9fac02dbe0014b6f7705
    gait_p0_00_vy_m0_10_h_p0_10_fit.npz: 8c7123a74710a25dda9c2cbc4456c5775eba9ce03b9abc2f9660809370698016
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.2
  problem_key: 7c6cad29fcf85de3
  stem: gait_p0_20_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h +0.10 m
  cost:
    total: 4624.5265432102215
    torque: 4544.884155925061
    posture: 79.6423872851602
  solve_time_s: 3.4589543330002925
  iterations: 9
  sha256:
    gait_p0_20_vy_m0_10_h_p0_10.yaml: 2400d8bf61e05c98b89c61eb22ca7fc21ed228f3004ede4fae2b5f01e67bd0ee
    gait_p0_20_vy_m0_10_h_p0_10.npz: 0ce136129d49d0357c41bd74bf44fcc87af3edb8bd9a1356fe82bc2d2f1e27f7
    gait_p0_20_vy_m0_10_h_p0_10_fit.npz: 2bdd3f63a59a0d8f7d639d10f7fcfa70039462e7fe76429f1c2abcd43ddc9571
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.4
  problem_key: a249999356869a53
  stem: gait_p0_40_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h +0.10 m
  cost:
    total: 4638.973879710911
    torque: 4520.307064886014
    posture: 118.66681482489706
  solve_time_s: 7.200931332998152
  iterations: 14
  sha256:
    gait_p0_40_vy_m0_10_h_p0_10.yaml: b6394b2b7d49f802ad08ebf1c94a8e29a0606d3a8b1cf7841d530469a159337d
    gait_p0_40_vy_m0_10_h_p0_10.npz: 8639241e6df9e177cef321f0f9c8da9dac55fbad25479fb86710e6a5e3a849bc
    gait_p0_40_vy_m0_10_h_p0_10_fit.npz: 8ad02c95d49cc401520b16a88f077f48c03a94a54aac88bd8c974111631d900b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.6
  problem_key: 300953c4df6fe878
  stem: gait_p0_60_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h +0.10 m
  cost:
    total: 4736.607611846847
    torque: 4595.198864271853
    posture: 141.40874757499387
  solve_time_s: 8.554268320003757
  iterations: 11
  sha256:
    gait_p0_60_vy_m0_10_h_p0_10.yaml: 22b3565a9a0be8e295b8b29828e32d66f26333691e2e4cba924518621ff4e446
    gait_p0_60_vy_m0_10_h_p0_10.npz: 3beb15c01c417de64de5f8ff3e80c9116326bf147afa99ba6ac022afa7500820
    gait_p0_60_vy_m0_10_h_p0_10_fit.npz: fe4fbed8eacc20198de764782ebe369ca4c6e0479b7c8b4d194e3f71935cd082
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 0.8
  problem_key: 0fcc37acc22d9fa4
  stem: gait_p0_80_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h +0.10 m
  cost:
    total: 4878.737675664143
    torque: 4731.595979807578
    posture: 147.141695856565
  solve_time_s: 3.1377682410020498
  iterations: 10
  sha256:
    gait_p0_80_vy_m0_10_h_p0_10.yaml: 771a3651d80aecda242508917eef8cb550878e3672d7387e5e5be292bcba34dd
    gait_p0_80_vy_m0_10_h_p0_10.npz: 58fcac47092f3e89e7d32067772114c1736acc01ec56af7796bdd6e39ece9714
    gait_p0_80_vy_m0_10_h_p0_10_fit.npz: 323cc34de6c88000d72993f233357944164f67d5b8ac43939fa3a769db98e4cc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: 1.0
  problem_key: d9ed26f4cc6bf57a
  stem: gait_p1_00_vy_m0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h +0.10 m
  cost:
    total: 5060.021141074381
    torque: 4907.410669108405
    posture: 152.6104719659761
  solve_time_s: 7.546818438997434
  iterations: 11
  sha256:
    gait_p1_00_vy_m0_10_h_p0_10.yaml: 3eb0d5eb607217d7a1b71e1ccfd76094ffab7f8a7658b4619965c7c3009fefb5
    gait_p1_00_vy_m0_10_h_p0_10.npz: 00b0ca2a2c5f63e6999f3e26664e9806500a079e18e0a57cedc0b2f981a071fa
    gait_p1_00_vy_m0_10_h_p0_10_fit.npz: 1d553e47447f742f3e19ec540bd67c03e1020a373f42464561f075bf11a33fc7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: -0.1
    step_height_m: 0.1
  worker: vm:2241
- speed_mps: -1.0
  problem_key: 830197ab8ce64b64
  stem: gait_m1_00_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h -0.05 m
  cost:
    total: 4532.262579662536
    torque: 4388.106301635975
    posture: 144.15627802656135
  solve_time_s: 5.621707853999396
  iterations: 29
  sha256:
    gait_m1_00_h_m0_10.yaml: bee8497b8dcbcb19f34bf6516affc3db02f354c95c7114db3485d3d42f6e0ff5
    gait_m1_00_h_m0_10.npz: 26c9b42fa89485c57f7ba9f7e35ccd3c2b02d5295ec5495e2f272fd786f1a160
    gait_m1_00_h_m0_10_fit.npz: 473a614b6d6af3bb04bd2efed9efb268689fc53ab3c820cda7c79775c5cd2655
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 7b06d231e1a356d7
  stem: gait_m0_80_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h -0.05 m
  cost:
    total: 4391.905257607829
    torque: 4250.257727669393
    posture: 141.6475299384364
  solve_time_s: 2.3488314999995055
  iterations: 13
  sha256:
    gait_m0_80_h_m0_10.yaml: de43bc30141168fae4ad6b169c2c35f6df2450d44e9c8207116d34ac10ee765b
    gait_m0_80_h_m0_10.npz: 5d1005216bd000b18227f401ab7ad5a98105910c9f3dbb0692badcfde8892ceb
    gait_m0_80_h_m0_10_fit.npz: a1617fc7fd27d6cea16a061f22f46ab19cf4fae64c68f010b65ab6c0c46de69a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -0.6
  problem_key: 922343b8aefe10f5
  stem: gait_m0_60_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h -0.05 m
  cost:
    total: 4299.716742871601
    torque: 4160.39098221874
    posture: 139.32576065286102
  solve_time_s: 2.157670346998202
  iterations: 10
  sha256:
    gait_m0_60_h_m0_10.yaml: ee9aac56edf0d69b130305522c25d0fcaa61827a44f2a4861ab3e604fe3b25d1
    gait_m0_60_h_m0_10.npz: e3ef1d437365bd6e753d682cbe6b749d0a3c1c1102d8a015c0f4e9b69d6797d2
    gait_m0_60_h_m0_10_fit.npz: 1a764b06a3d979572fe55c8c56168cfa6d377d041cdfa38e78f48c6dee874802
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -0.4
  problem_key: 11f440fe0fa109ad
  stem: gait_m0_40_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h -0.05 m
  cost:
    total: 4244.099482275299
    torque: 4109.757710041188
    posture: 134.34177223411072
  solve_time_s: 3.104442863994336
  iterations: 12
  sha256:
    gait_m0_40_h_m0_10.yaml: 3e871ded9d5da1e83e360d30b6249b9fd30c9b096ab6796e4cd09754a80b3fdb
    gait_m0_40_h_m0_10.npz: 83567e9f85de4e8a71a179154505e11e92479a963fea4263541e71a8a0fda653
    gait_m0_40_h_m0_10_fit.npz: 702612bd96e374f7810acc1daee2e5aa7dada4ebe1346af0d76c6ae0a7c51974
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -0.2
  problem_key: d9475788e4a8196e
  stem: gait_m0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h -0.05 m
  cost:
    total: 4247.458256211026
    torque: 4153.6319805487665
    posture: 93.82627566225993
  solve_time_s: 2.136815021003713
  iterations: 11
  sha256:
    gait_m0_20_h_m0_10.yaml: 3c24039d9c5ff944faeaa17df57331973ae4dd618c06b899665cace7a936bc86
    gait_m0_20_h_m0_10.npz: ab6620fb97bf5df4461d802eea25c98d1d559cf2fb1ef5bf8464add90f48d88a
    gait_m0_20_h_m0_10_fit.npz: 2560b63bbc60d3240e3a6b21762a933744c16f842283d4fea3cb91f0c4cff9f0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: 0.0
  problem_key: 24b874cd0d645f2e
  stem: gait_p0_00_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h -0.05 m
  cost:
    total: 4276.272072371742
    torque: 4192.814548221011
    posture: 83.45752415073088
  solve_time_s: 1.7412020479969215
  iterations: 10
  sha256:
    gait_p0_00_h_m0_10.yaml: 0b17d2846f77f97b24409a54fcdeb9b838b5d9f7c6b1a5e1f947db449bb4e9de
    gait_p0_00_h_m0_10.npz: 233dedcce296771498f330833c949e8bf0f3c701fef02716962105a6e40b9d08
    gait_p0_00_h_m0_10_fit.npz: 06c869fa3cfb194e7cd0bac64e9365ff76d2a951045a44c98182a5ad90cec8e9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: 0.2
  problem_key: 1083d1553be36816
  stem: gait_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h -0.05 m
  cost:
    total: 4303.666647440699
    torque: 4209.668311245105
    posture: 93.99833619559426
  solve_time_s: 2.899589931999799
  iterations: 11
  sha256:
    gait_p0_20_h_m0_10.yaml: b5126c384152b42d31d2f13e3d98bd092562b5c4879d4e2979ea93873da78f60
    gait_p0_20_h_m0_10.npz: e7c140f720a53a8cb28a7341183043ed72f28105351fe0514343880277d02508
    gait_p0_20_h_m0_10_fit.npz: ed97cb0f0c6341410dd539162cf5535bbe7bd0829cef27623e0b0a1f602969e4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: 0.4
  problem_key: b518167d52272cea
  stem: gait_p0_40_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h -0.05 m
  cost:
    total: 4358.733253620666
    torque: 4229.443951890579
    posture: 129.28930173008638
  solve_time_s: 4.446048120997148
  iterations: 11
  sha256:
    gait_p0_40_h_m0_10.yaml: 483138f4c2bb1556effa2b131e71554b2de0ff2b04c9a4d81670575373b0ea0f
    gait_p0_40_h_m0_10.npz: 4ed84c50fcdbee545b69ce5a76bd8210c6836a8ebebfff339cbb81572cc52320
    gait_p0_40_h_m0_10_fit.npz: be497bf59fb5ef233a8bbe463263a0357b826feb067ff9800950d5309ad88c9e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: 0.6
  problem_key: e8a2740b2c5d5b88
  stem: gait_p0_60_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h -0.05 m
  cost:
    total: 4466.803649664135
    torque: 4333.1427940689555
    posture: 133.66085559517944
  solve_time_s: 1.969796747995133
  iterations: 8
  sha256:
    gait_p0_60_h_m0_10.yaml: 986fee8d6fba4ccd0480baf222e58aa2b177728877f2032a8bc9bd0e048a06ef
    gait_p0_60_h_m0_10.npz: 1ac081ebe5af0b6632d6dee24e65b0b4053107383810a77b8e0af94d5594266e
    gait_p0_60_h_m0_10_fit.npz: 4ee435803283770dae955bf12114ff4c28f545a14cc8163c0ae4d3f6493fee3b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: 0.8
  problem_key: 308c57a37dec4b0a
  stem: gait_p0_80_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h -0.05 m
  cost:
    total: 4606.131527015243
    torque: 4470.631747833797
    posture: 135.49977918144572
  solve_time_s: 1.301470613994752
  iterations: 8
  sha256:
    gait_p0_80_h_m0_10.yaml: 98b75b20977293fcf4c3ad7073a53f330514e27ecf88ab773f8dd43d2edd9495
    gait_p0_80_h_m0_10.npz: 7d880da3803642c0fd616006e07c936255f5d68ad1d776b163f2a1473135838e
    gait_p0_80_h_m0_10_fit.npz: ed2262908e9d36b3e6a2be572fc35e86bf0309734611780ba6d36d7fec705053
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: 1.0
  problem_key: 557ce37bccc6253b
  stem: gait_p1_00_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h -0.05 m
  cost:
    total: 4775.190283861113
    torque: 4638.229238051068
    posture: 136.96104581004525
  solve_time_s: 1.6718885180016514
  iterations: 9
  sha256:
    gait_p1_00_h_m0_10.yaml: 4768e3c0998d39b8bbb8b489dac382419b4704a215c7b79b2200b69ae0107b54
    gait_p1_00_h_m0_10.npz: 7d71ccb9502d81ce2951266da815ec71200b0694c3d76d85014b847d1dd07507
    gait_p1_00_h_m0_10_fit.npz: b20f24362e74e1613f9886d19f6c80e688bd1ef58f32fb3ad6b990e892cf9d94
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.0
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -1.0
  problem_key: 2629446ff4d2aa2e
  stem: gait_m1_00_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s
  cost:
    total: 4270.209243824626
    torque: 4133.36708204057
    posture: 136.8421617840567
  solve_time_s: 2.4375727850056137
  iterations: 14
  sha256:
    gait_m1_00_h_m0_05.yaml: a99f9096710c08a62914324a23da4c108f85d1ec0ea77a2cc115ffb2c43563ff
    gait_m1_00_h_m0_05.npz: b2ea59341e5166828756993938a5c44b468720b6d4db926c2ad330315d1afd89
    gait_m1_00_h_m0_05_fit.npz: 61b50fadf2af73ac654a6c8d1e20dca5e7e95040a1009a0b222d28e328a9664b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 2f800760f990628d
  stem: gait_m0_80_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 4124.925979935866
    torque: 3990.131802409106
    posture: 134.79417752675982
  solve_time_s: 2.517247910000151
  iterations: 14
  sha256:
    gait_m0_80_h_m0_05.yaml: 39f297653dfc9170c4f71574fe1c4d8dc7a24c02f25c21d3d781a5e1ed36d960
    gait_m0_80_h_m0_05.npz: 8bdef818c3286e8e7eb9c47772484ff765f4ff4da5c669e3ad0c9a7c2d88499b
    gait_m0_80_h_m0_05_fit.npz: 8af46196ab2701a66e5d1684402fc1c339aae55bd12eee127fdb358ca998c58b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: -0.6
  problem_key: 9b9e80a470135ceb
  stem: gait_m0_60_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 4026.550874996182
    torque: 3893.665624175342
    posture: 132.88525082083984
  solve_time_s: 3.2481794169943896
  iterations: 19
  sha256:
    gait_m0_60_h_m0_05.yaml: 827d88efd7d7e4db34cc1489b8a315f20b739c4226513128b0a277363b43c28e
    gait_m0_60_h_m0_05.npz: 18f7ae9e51781e013d5ff1c9aee5b495cd730a5da4b888618136894b112a6413
    gait_m0_60_h_m0_05_fit.npz: 72f2bf418cd1e3f4f16be2de9c5d5c444b7a8119c104c6c6b9ff867e6557ffc4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: -0.4
  problem_key: 3476579f121d65aa
  stem: gait_m0_40_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 3964.811422486692
    torque: 3836.7643122289533
    posture: 128.04711025773886
  solve_time_s: 7.424507880998135
  iterations: 22
  sha256:
    gait_m0_40_h_m0_05.yaml: 9148dad7aadaec8513c9c37b207cc36d8c9ed6441b6d6c38246d668594d43263
    gait_m0_40_h_m0_05.npz: c01a3faf16752d8b8171421d700b408cfbca87e8b058358b592d8fcbab8ab440
    gait_m0_40_h_m0_05_fit.npz: 9a093a55bf930c5fda145d8a05f8286ac1c7491e335819d8087298ee2ab864fd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: -0.2
  problem_key: 7c2e36081136a1f4
  stem: gait_m0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 3962.4148674248218
    torque: 3872.5924533031734
    posture: 89.82241412164815
  solve_time_s: 5.9576168449930265
  iterations: 28
  sha256:
    gait_m0_20_h_m0_05.yaml: bd3fdf7f3c079ce1e48666119824ba110de44221ee76d182a0d669b8bd6894ba
    gait_m0_20_h_m0_05.npz: 67532476b7305d44188ae94b0504ea4a74f9566765e23ce526af96d65eb67f95
    gait_m0_20_h_m0_05_fit.npz: 77f7d73a596d1d32112869ebbd75b773810a3bfce40337db1ada570f27edc3b7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: 0.0
  problem_key: f578f6b0f71618c6
  stem: gait_p0_00_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3986.3096077958717
    torque: 3906.068225774263
    posture: 80.24138202160866
  solve_time_s: 4.070805497001857
  iterations: 24
  sha256:
    gait_p0_00_h_m0_05.yaml: e4eff62a98b8046518702d0b4158558e50f46c1f010a0f2ddb10d700d16f66bb
    gait_p0_00_h_m0_05.npz: b13a51685e011f5ebf0a9549cddb88e0ea36d709c2416a225aab2119b4444a7a
    gait_p0_00_h_m0_05_fit.npz: b6c542be450e9af7e679097b1ba65143677120f4752dd7e0472986c02542a2f0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: 0.2
  problem_key: 297bd16159092aa7
  stem: gait_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 4008.827476661033
    torque: 3917.772863368826
    posture: 91.05461329220687
  solve_time_s: 4.052364499999385
  iterations: 25
  sha256:
    gait_p0_20_h_m0_05.yaml: 4088820d8c729150fd91519f73a6b1becd61a96d4d347d36cacacaeb805a7a1a
    gait_p0_20_h_m0_05.npz: 306ca6c082fd3e42938a9a421da1e054050afcefa88d7989a998831f1bc63db9
    gait_p0_20_h_m0_05_fit.npz: 1212942a0337b9e9fa14bfee3491ee0349d97422baa7111d227144ca77301ebb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: 0.4
  problem_key: 5f73772feb6480e7
  stem: gait_p0_40_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 4058.872014662229
    torque: 3932.053904999717
    posture: 126.81810966251233
  solve_time_s: 6.43749196799763
  iterations: 21
  sha256:
    gait_p0_40_h_m0_05.yaml: c16e36d02bc84ff32cece73ef06145eb45129091e9e77e7c759a64622e4fa53d
    gait_p0_40_h_m0_05.npz: a674ad715a0fbe26dbc1b02ff0996ce96db5bca4013ba9ba02d847e33b7617d2
    gait_p0_40_h_m0_05_fit.npz: 53279d5b0cc863d69aceab8e10d9858886d9fdc753054d6463ff3a791a756ff1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: 0.6
  problem_key: d1f7421873b94965
  stem: gait_p0_60_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 4163.842446953217
    torque: 4031.6711194611976
    posture: 132.17132749201988
  solve_time_s: 6.473178495005413
  iterations: 19
  sha256:
    gait_p0_60_h_m0_05.yaml: 53127f814add24d3924bcde648004aa804b1d19df865f2a69be2a6b477ec4710
    gait_p0_60_h_m0_05.npz: c45597d358ea28ad5a3f5ca4620f6b1748ac04f1dcb53aa82d8d84dfbd3243d5
    gait_p0_60_h_m0_05_fit.npz: eb70ed7b67b620a8922cb6efbebbdc0bd7376a46cefc5f11eb3dfa3e97f68965
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: 0.8
  problem_key: 3bc87ed546a82c76
  stem: gait_p0_80_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 4301.169334382683
    torque: 4166.467874717394
    posture: 134.7014596652892
  solve_time_s: 2.5910143950022757
  iterations: 15
  sha256:
    gait_p0_80_h_m0_05.yaml: 01e66ddc7336effb2a94a6cd8ce2d1a547a5892a9ea779982b991c1077091b00
    gait_p0_80_h_m0_05.npz: f417d0d4d11b8ed910cf657626c5d5f543c84d76535273111521b32484e2a578
    gait_p0_80_h_m0_05_fit.npz: f013813afdb96b776b0e8a18cebc8df86ca2ac347a3b60ffff7dfef806659125
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: 1.0
  problem_key: 0ee59335a8f54e4a
  stem: gait_p1_00_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s
  cost:
    total: 4469.14470828639
    torque: 4332.5505310988
    posture: 136.59417718758937
  solve_time_s: 2.947167457001342
  iterations: 17
  sha256:
    gait_p1_00_h_m0_05.yaml: c9580b0bc98ff70958bbf65c5443548692d9727f012a99b01e8099085553379c
    gait_p1_00_h_m0_05.npz: f38132ffa129590336104eb9108928c2fe4d1c10dcdc183d1f4687263a9f9446
    gait_p1_00_h_m0_05_fit.npz: 1fa73377b1aa5ae6e07b4a0ad98d38b76aacd7e1fa07f472aa4be6eca24b9cfd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.0
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: -1.0
  problem_key: 8e38ea7d36d3f20d
  stem: gait_m1_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.90 m/s
  cost:
    total: 4036.972777734119
    torque: 3905.7538415858717
    posture: 131.21893614824754
  solve_time_s: 2.1977724699972896
  iterations: 19
  sha256:
    gait_m1_00.yaml: 3e69be18ec83367146e1d067bfb93872864ca4b64168d369cae6d38c03b59826
    gait_m1_00.npz: f302453251e2767fc5cdd6c32fda4c962803ca36b2acaac1e8ab408738dd8b60
    gait_m1_00_fit.npz: 591f56080f1e85f8868ca2f8b354d691604152e53808039c7c3ef346f000d04a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29315
- speed_mps: -0.9
  problem_key: dd7a95af6fa76aa7
  stem: gait_m0_90
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 3949.858275945399
    torque: 3818.446225742389
    posture: 131.41205020301
  solve_time_s: 3.878643200005172
  iterations: 14
  sha256:
    gait_m0_90.yaml: 4e3349c22ea022124fa7cad6aefab7d35114ec66369cd15a7a73ca3d877c8091
    gait_m0_90.npz: bfda15aaf24fdd70148527b0454b806849674ddadee932630b14b322905a3d3b
    gait_m0_90_fit.npz: d03981e313865cf0bca55ffc200aaf75efd3f0e1b451f9ab0c4abe98f959b8e3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.9
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29392
- speed_mps: -0.8
  problem_key: 1ab14d71caa858b4
  stem: gait_m0_80
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.70 m/s
  cost:
    total: 3874.9304490077316
    torque: 3743.726221147854
    posture: 131.20422785987742
  solve_time_s: 2.5284147419952205
  iterations: 12
  sha256:
    gait_m0_80.yaml: 5b8f6baaf0d64fcaa5ca3e89432f9eef9bbf05cdde835b192b1153715340c3b5
    gait_m0_80.npz: 638b2a952fbb5b0209332da3be30c5513faf48738df61cfdbd582d8d960c36d0
    gait_m0_80_fit.npz: 507a5051538ada5604c080c7926e751882c0b48560aeb410dfa791178049924d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29392
- speed_mps: -0.7
  problem_key: e0b103fc7aef97a9
  stem: gait_m0_70
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 3811.1874459854057
    torque: 3680.5247619356282
    posture: 130.6626840497773
  solve_time_s: 1.3490318190015387
  iterations: 13
  sha256:
    gait_m0_70.yaml: e66a4c3f379959f4801f5272c42eea3b821f3cc2e8eeb722eaf6e88d60b11613
    gait_m0_70.npz: 8ecbc10371145e5418772cf284a57ed5b5990bca4418b649aa7d662047ea653e
    gait_m0_70_fit.npz: 63ce7ee61a3aaacec4a74b387b76731b6826af66165ed291d6e4702f1da56a79
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.7
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29392
- speed_mps: -0.6
  problem_key: 79c481ae1a8dba5a
  stem: gait_m0_60
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s
  cost:
    total: 3757.512968152024
    torque: 3628.220989790409
    posture: 129.2919783616146
  solve_time_s: 1.4581113230015035
  iterations: 11
  sha256:
    gait_m0_60.yaml: eefe1537f0b4c92d392899358d25fcb93fadcfb666953eba94fc516497833343
    gait_m0_60.npz: 2a4f90c79a5c649ca32aa3864c3aef7297988e272b1fa3f966047f1079e302e3
    gait_m0_60_fit.npz: 0d41b8aa9eaccde45310e55b292785e4ac98671947d850900a91b017c18d744a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29392
- speed_mps: -0.5
  problem_key: 02069e735c5bfea4
  stem: gait_m0_50
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 3715.027077792505
    torque: 3588.7533041365155
    posture: 126.27377365598983
  solve_time_s: 1.3562869189991034
  iterations: 12
  sha256:
    gait_m0_50.yaml: 4b3bb0a147838ae30e6bb9d1849e518778f571d96e5bbc3d436bbaee98b0edc5
    gait_m0_50.npz: 8696d58f886fc4662de0913677c48b923f53e845a8cb7104b648ebbc0e566d58
    gait_m0_50_fit.npz: 775189df55fc9c3b36cab909568c4d46bcbc56124a16d6a22d6ed7820f3958bb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29392
- speed_mps: -0.4
  problem_key: 56c64d2c09d1abc9
  stem: gait_m0_40
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.30 m/s
  cost:
    total: 3684.280324073773
    torque: 3563.956405812847
    posture: 120.323918260926
  solve_time_s: 2.3902265729993815
  iterations: 22
  sha256:
    gait_m0_40.yaml: 7116ec36ee44740b8366ea44946554e7ac5d03b270a277b5442cd897a4b760f0
    gait_m0_40.npz: 29d8c231411a8e8f0c4315ac541354ca7f8c01ad86f85d8deaf8e280126eefe7
    gait_m0_40_fit.npz: caf9b470301710d468870a2016cde56960f963c608bac09ecfbca6dca0385014
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29392
- speed_mps: -0.3
  problem_key: 8f7ec8ecab758486
  stem: gait_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 3670.5003992807397
    torque: 3572.771590251447
    posture: 97.72880902929295
  solve_time_s: 1.913655693999317
  iterations: 13
  sha256:
    gait_m0_30.yaml: f56913e18385ab7bc121787749ad28c25c306d670122057fec9efa4f725e57b7
    gait_m0_30.npz: 8f922b7f2c4a652b4c834d618596000fce7cf89d3b86b071313550e2578010c3
    gait_m0_30_fit.npz: 034c848976e5359e35de31aad5c434bc6ba3ff4d9bb82f07e48be568fa1a4b13
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.3
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29392
- speed_mps: -0.2
  problem_key: d13ad29ba6d77bcc
  stem: gait_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.10 m/s
  cost:
    total: 3676.551411981611
    torque: 3595.807848618568
    posture: 80.74356336304312
  solve_time_s: 1.1475806559974444
  iterations: 11
  sha256:
    gait_m0_20.yaml: 3e9d571a9f09f88672e07172e4f4ef61a30ed8d6c270cf48b6f92cea5d414a86
    gait_m0_20.npz: f388d9d382228cb5553f8f58b78f9f4d68d38abc6f9779d3fcb3e84e6bade269
    gait_m0_20_fit.npz: 2468f35fa50ee193509b9d4ea595a078954439b3c5cc747ec28853c40e84d7ea
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29392
- speed_mps: -0.1
  problem_key: e7a193cb015af01b
  stem: gait_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3685.8576783380745
    torque: 3613.232322127683
    posture: 72.62535621039153
  solve_time_s: 1.2478252220025752
  iterations: 11
  sha256:
    gait_m0_10.yaml: cb295eeba3c6749e0e51343cd512c071e68dd1026076dbedad8d87be48faf6c8
    gait_m0_10.npz: cd149d909ea2c2fefb4cc2262a07440d503652926d1ff31978d68c919174c57b
    gait_m0_10_fit.npz: be4e44536f25f106bc835df4da69d06088f4a9cd9b9efb3975a3701be724f049
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.1
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29392
- speed_mps: 0.0
  problem_key: df2d6b0d5b47ca34
  stem: gait_p0_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: cold
  cost:
    total: 3694.4014958569655
    torque: 3624.128152201423
    posture: 70.27334365554289
  solve_time_s: 10.263600233993202
  iterations: 78
  sha256:
    gait_p0_00.yaml: 9aa20c37db1127f9fee75e64a0d5e1c0709c3da6231aab9e5dacdec71dc077eb
    gait_p0_00.npz: 4f217300cfd39af99b7d87808ba3515766910910fde209b8d58ba6e68ddde8b0
    gait_p0_00_fit.npz: 8dbf30e9477ba33a5adc3059a3316270afa99b67cc0c7c4b919be159f9f1a758
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29315
- speed_mps: 0.1
  problem_key: f01eb35513a754a3
  stem: gait_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3701.4089985061105
    torque: 3628.3752235431493
    posture: 73.03377496296125
  solve_time_s: 1.266199105004489
  iterations: 11
  sha256:
    gait_p0_10.yaml: 0d97c06a2808af7543d319edbb2b98eed601db023c08b323aa8b4517198c3bbc
    gait_p0_10.npz: 8b05b84aaeeb158f759f502d0fb88d239325bdcb79fd08749eb8578c987d34e0
    gait_p0_10_fit.npz: beecd58e76a60e1589d3a404d949a087bddab5592a70a75ea5b313caa901a800
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.1
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29315
- speed_mps: 0.2
  problem_key: f87bc6820a23c55d
  stem: gait_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.10 m/s
  cost:
    total: 3707.2183084168196
    torque: 3626.5487539070014
    posture: 80.66955450981821
  solve_time_s: 1.2938706900022225
  iterations: 11
  sha256:
    gait_p0_20.yaml: 4a5ff47217927de4113dccddcc33f954755f806c542d0f7feb2ef5401007f8cc
    gait_p0_20.npz: de8d142be75387b12ab239a69b5959432fdf5add75f1c236fd11326470dce842
    gait_p0_20_fit.npz: ed537c9613a455e1a38a8fec2a0a500b08fc2fae57e35671cfd6d10ad4f4d430
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29315
- speed_mps: 0.3
  problem_key: 057f3c73cb9c9e5a
  stem: gait_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 3716.0504471455733
    torque: 3619.4030825078785
    posture: 96.64736463769468
  solve_time_s: 1.4981609560054494
  iterations: 12
  sha256:
    gait_p0_30.yaml: d608a83f40e8d8f98aead83160fcb96207ef7c953ce32341538b6d737863fcc3
    gait_p0_30.npz: 2508b51279c68d0f538a2447839eb9d72931b6d3a85517276cff0b0290383ded
    gait_p0_30_fit.npz: 5187d83c59f56ac159cbec086ce592d5eadf0a949ebb34032c918af3c5318eec
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.3
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29315
- speed_mps: 0.4
  problem_key: 9dc4b57bcdeaf1ec
  stem: gait_p0_40
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.30 m/s
  cost:
    total: 3744.9665562006257
    torque: 3626.4800271742397
    posture: 118.48652902638618
  solve_time_s: 1.4038770680053858
  iterations: 13
  sha256:
    gait_p0_40.yaml: f6d01d35c99fba8895bca76007b2e38f06e5c2dc543de68ef3a65ec6ee0a7452
    gait_p0_40.npz: 7696a623f25c089350496bf5d971f6d87f96a93d9d5582e1e5aea9492f018bbd
    gait_p0_40_fit.npz: e5b766ace35f4fc7615ac8cf0c70995e123f72bd2975fa3bfe613a9146c8bcb4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29315
- speed_mps: 0.5
  problem_key: cacb21f3ef4930aa
  stem: gait_p0_50
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 3791.2593530568215
    torque: 3668.1122149641847
    posture: 123.14713809263705
  solve_time_s: 1.5151721680012997
  iterations: 12
  sha256:
    gait_p0_50.yaml: 946d01d5c6965dc18f7b75e659e7030ce4366d4d81a634dfd029bd902240c089
    gait_p0_50.npz: 21017d3d2dadda494bc87b5fca7bc532b9ccba6e8ff0d6aafe8dc010e1c99a28
    gait_p0_50_fit.npz: 26595a5d949490d2332c363575b3f46b727ce66c68c46a1465fd901f8596276a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29315
- speed_mps: 0.6
  problem_key: b670e75d4d4fa72b
  stem: gait_p0_60
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s
  cost:
    total: 3849.797344314095
    torque: 3723.8361164829125
    posture: 125.96122783118244
  solve_time_s: 1.2583231009994051
  iterations: 11
  sha256:
    gait_p0_60.yaml: 60dc15d512403c421c08d51579cc05ef0d700faeb6f39eaf7942e8ae94776a3b
    gait_p0_60.npz: 01d805f43b24cc0f62f19557675ba71856983c0140597742830896e6f6328d09
    gait_p0_60_fit.npz: b0da609cf4dadbcda1c0bda0038e6b72cbdb731d8a8bba139967f05d097aec55
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29315
- speed_mps: 0.7
  problem_key: a2b14db529a07f20
  stem: gait_p0_70
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 3920.1139047755287
    torque: 3792.113860621563
    posture: 128.00004415396552
  solve_time_s: 1.0787368150049588
  iterations: 10
  sha256:
    gait_p0_70.yaml: 7366aba992f7d5f4418e916f7466205090287b68c72471dafef2d7d363cdf253
    gait_p0_70.npz: ade41506bbd90ef84d4d4c9c1bbcc4fa5215462f5721c3e312e3df944fd31316
    gait_p0_70_fit.npz: 143ea9e36af7668f9e934ff859ae3d6d1d07918bd01311faa1e4d3ee1f996903
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.7
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29315
- speed_mps: 0.8
  problem_key: f725eec18dd579d3
  stem: gait_p0_80
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.70 m/s
  cost:
    total: 4000.3029507964275
    torque: 3870.451729568167
    posture: 129.85122122826056
  solve_time_s: 0.9628126399984467
  iterations: 9
  sha256:
    gait_p0_80.yaml: a6ccdf44b20f66ecb6aa0e520143e84c859bc8572fd545f053961cdad9d0d253
    gait_p0_80.npz: b3093867c585ea4910529c5e802a92f4dadf25b25fd8c8ed60af9293a701911b
    gait_p0_80_fit.npz: 86f3f2470e58125b7ca2eb4ca79086bbf077c5254b8a20abbf8c3d6274b7442f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29315
- speed_mps: 0.9
  problem_key: 75539ac89c852351
  stem: gait_p0_90
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 4090.2042393158786
    torque: 3958.4932571392683
    posture: 131.7109821766104
  solve_time_s: 1.8680484270007582
  iterations: 9
  sha256:
    gait_p0_90.yaml: 32a7ab19d4da2764a8f1178f99e45cdfe760f93e7e29d8ac3f358efd02ebc7ab
    gait_p0_90.npz: 36362919513bc43d77993ae80f4835c44ae944e1663c0c41d6763de84889e027
    gait_p0_90_fit.npz: 8d7763d03765c399ffc16a258c59b2e7ecc8b24044d2b035079c86dc0bb3912c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.9
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29315
- speed_mps: 1.0
  problem_key: 8deea372331d3952
  stem: gait_p1_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.90 m/s
  cost:
    total: 4189.919980661842
    torque: 4056.047468126383
    posture: 133.87251253545833
  solve_time_s: 3.1325636689944076
  iterations: 9
  sha256:
    gait_p1_00.yaml: f91f155dac5e4c3a9ab12492bf91edb916021f440701b6d521cef2e0e9ef1615
    gait_p1_00.npz: 52946702b204902b7a763fbe0dbdd52c63512e57718f080c7ead4c6e82a1c739
    gait_p1_00_fit.npz: 15d41da9c84c48b8ef36c2968e33e2b371ceafb79346e06471accfdeef7bd072
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:29315
- speed_mps: -1.0
  problem_key: a57f2be0f12df8e8
  stem: gait_m1_00_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s
  cost:
    total: 4479.637085041795
    torque: 4348.930504328424
    posture: 130.7065807133716
  solve_time_s: 2.1793368330036174
  iterations: 13
  sha256:
    gait_m1_00_h_p0_05.yaml: bab7b5354463541a868b17853fd473010af914a54f5e0f7eceea4108452aee29
    gait_m1_00_h_p0_05.npz: 6565d11e311460a7ad8c428ad0bbea16a28c4edec890f3db9bbab1ce5e466e21
    gait_m1_00_h_p0_05_fit.npz: 95e33c59da8e5224a0f30155b61bba99946886714f7019f99d85f745b36e0ffd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: -0.8
  problem_key: ef5e2ad6c38b4073
  stem: gait_m0_80_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 4323.0625978744465
    torque: 4192.716384952342
    posture: 130.34621292210414
  solve_time_s: 3.3323210920061683
  iterations: 18
  sha256:
    gait_m0_80_h_p0_05.yaml: 06ab6aa608b659c47a65d8ea86950dc128fb3d82859f62348477476e0a59d90a
    gait_m0_80_h_p0_05.npz: 5511a9f952018cb6416611437458fdf3b97aff4d13cefb46db16d7b05c87b739
    gait_m0_80_h_p0_05_fit.npz: eda78d704e24527d84d09aad12af82f55c2d4a9e1d3fef3a84d975fd689047bd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: -0.6
  problem_key: e3ffb0cbc332406e
  stem: gait_m0_60_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 4208.375388182557
    torque: 4078.268889619972
    posture: 130.10649856258507
  solve_time_s: 3.6276129850011785
  iterations: 21
  sha256:
    gait_m0_60_h_p0_05.yaml: 87f7744944b979273f7264c5c535f206cbb51e65e6a2419b5dd95377ced02382
    gait_m0_60_h_p0_05.npz: 2e2903529a6a5449acee0e8fb7a76b444b8931e7009212663a4a9de51a491cbd
    gait_m0_60_h_p0_05_fit.npz: fd39fa9cd85572523c068f2aca2d4ce55475774c89aa7a27ad19c5237ea6b64b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: -0.4
  problem_key: 2ccb0f8901ed8494
  stem: gait_m0_40_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 4131.769929652784
    torque: 4007.7018364320097
    posture: 124.06809322077424
  solve_time_s: 7.347760356002254
  iterations: 25
  sha256:
    gait_m0_40_h_p0_05.yaml: 31cf78021e114c6d29400496ea9820413a6ee12a57df510f1b7721c902a177a2
    gait_m0_40_h_p0_05.npz: 09cd4a92d8cb501a669867e874e59779adb6c71a8c4ef86a4ae72a1bc9426efd
    gait_m0_40_h_p0_05_fit.npz: 4b2d8fd0ab7f4ca9cc1d82de34dac832c65b71351f00e4506abb0358fca165f9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: -0.2
  problem_key: f7995b150070d6b8
  stem: gait_m0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 4111.137506616098
    torque: 4019.9611762378777
    posture: 91.17633037822031
  solve_time_s: 5.8173737290053396
  iterations: 27
  sha256:
    gait_m0_20_h_p0_05.yaml: b54914eefa7ac3683947e6d3ee5a4605174c6def2560542413268fbdcf851e3a
    gait_m0_20_h_p0_05.npz: 1571fb2488317f5484affd1c09d4b2853d295e1b583d6becf9f2b7e292965409
    gait_m0_20_h_p0_05_fit.npz: 795cd571965a18f7fde3de256b8ac0194aaf201c5ebb2a547bbe66a4924133bf
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: 0.0
  problem_key: fcceac54943ab040
  stem: gait_p0_00_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 4123.409099406429
    torque: 4042.8398532716797
    posture: 80.56924613474897
  solve_time_s: 5.001228720000654
  iterations: 25
  sha256:
    gait_p0_00_h_p0_05.yaml: 76fc3eb5a228ca91448b3d07c56bc408034ef3d3a593cbaceecfe329a6c29a19
    gait_p0_00_h_p0_05.npz: 75dd65f8348432ba127dad4dde3c8558983d8c2f5a622426482f4a4f3f7fc52e
    gait_p0_00_h_p0_05_fit.npz: b90f3c22f4a7e2b47efb77c1619191b56b4a650559a8bd10d7bfe99933e62e46
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: 0.2
  problem_key: c9b144908dfc568c
  stem: gait_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 4138.959415566905
    torque: 4048.1536363171917
    posture: 90.80577924971288
  solve_time_s: 4.655897593998816
  iterations: 28
  sha256:
    gait_p0_20_h_p0_05.yaml: e2f5d4b0a8a2d89269b148980eb784631accc943f039b6b649ff43703e1e33be
    gait_p0_20_h_p0_05.npz: c36c9437b00810f38c8280a08d624c1b097e94486123f201f4b17f6e65e42414
    gait_p0_20_h_p0_05_fit.npz: ff89a7ba0c8f7cfa1ae2c98b5ca726f241cc74c9f5366bf7a99a05cd7e951452
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: 0.4
  problem_key: 0b263fbfb23b218c
  stem: gait_p0_40_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 4185.658568436374
    torque: 4060.288018906883
    posture: 125.37054952949111
  solve_time_s: 5.9612051410003914
  iterations: 19
  sha256:
    gait_p0_40_h_p0_05.yaml: e5f61ca44c3aba0e4190f8a8f3d396aef8090b03799f1fcf717b70d8c3ea72ff
    gait_p0_40_h_p0_05.npz: 0400c76094a24e6f8fa97b8251ea38bedc3795b0a47c3d8b62f8a368b03a4afa
    gait_p0_40_h_p0_05_fit.npz: a843aa16acae6f22c4bf517aba1640de9560ef91d8a32ff6cd9a90d8d5c44d3e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: 0.6
  problem_key: 0cdffbe7028a16e5
  stem: gait_p0_60_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 4292.034085139357
    torque: 4159.966778108011
    posture: 132.06730703134565
  solve_time_s: 4.722785474004922
  iterations: 14
  sha256:
    gait_p0_60_h_p0_05.yaml: 0ecd7d1bee99f4260111d94e86fa6a3fe5bdcd92e3bf13f54fd25dc009a84055
    gait_p0_60_h_p0_05.npz: 25198e953d1582908fc1982a97a194da69419a775fe9cdc1e2a2da7454943188
    gait_p0_60_h_p0_05_fit.npz: 7c61cfd60f81e31502096145b402abb51c282e64cbab45320d2b8281b86f49a9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: 0.8
  problem_key: faf99b4faf4bc296
  stem: gait_p0_80_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 4437.399134007392
    torque: 4301.225539714139
    posture: 136.17359429325265
  solve_time_s: 1.1868752969967318
  iterations: 8
  sha256:
    gait_p0_80_h_p0_05.yaml: 7606b4dc674e199fa49915f5c595c8130a593d8463cd88e4e0e2fe07bdbbef5f
    gait_p0_80_h_p0_05.npz: bdb503eeef05bbc81176c6f56e9c44727ba3ffa3db302f03d29730a4f4a01b9f
    gait_p0_80_h_p0_05_fit.npz: d68fbab98ae8208beb45d61a1510eef0f96dc2f507ee0ecad70d1eb3bf9b953b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: 1.0
  problem_key: ad69bd82891b6e6b
  stem: gait_p1_00_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s
  cost:
    total: 4621.128869333748
    torque: 4480.243089354607
    posture: 140.88577997914152
  solve_time_s: 2.343724001002556
  iterations: 10
  sha256:
    gait_p1_00_h_p0_05.yaml: d3bc9c30dcc1f86068551328df7b244968b269880d7ca98292116604a2235372
    gait_p1_00_h_p0_05.npz: 895dc60db3bf921516c00296533d9c7c2b1596b9e51f60f2ae87b677f4429b22
    gait_p1_00_h_p0_05_fit.npz: c10140caa727cf2cb22e38d247dff33506315c836acecbce65c72d862574b811
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.05
  worker: vm:29666
- speed_mps: -1.0
  problem_key: dbded1b8ce76b636
  stem: gait_m1_00_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h +0.05 m
  cost:
    total: 4902.792783704448
    torque: 4772.835767133019
    posture: 129.957016571429
  solve_time_s: 1.78806307099876
  iterations: 12
  sha256:
    gait_m1_00_h_p0_10.yaml: 99099175655ea078dac665f329750dd35ee78759ef1f51bffed27c79415107b7
    gait_m1_00_h_p0_10.npz: a256e020aa0d51412f7a3da826c3252d2a7dce089704c88f8116d8417ab2f3cf
    gait_m1_00_h_p0_10_fit.npz: fa0bdd82deec2fc3bde575328e9a695a2db0fa7fdb35fd4149b825cc4163ef54
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: -0.8
  problem_key: 523d86d549c6bc7c
  stem: gait_m0_80_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h +0.05 m
  cost:
    total: 4750.455216573595
    torque: 4621.19185240239
    posture: 129.26336417120444
  solve_time_s: 2.4163687549953465
  iterations: 11
  sha256:
    gait_m0_80_h_p0_10.yaml: 68db0b83049c38c46c2b16a9a8af55ff68ace0d19e91dd979b6fe6377067e342
    gait_m0_80_h_p0_10.npz: 4ab0298e77055d522e9f4c0d818f084dc82a945645eef83fec7243d9a19cbdc2
    gait_m0_80_h_p0_10_fit.npz: 30b1e25202c784899b0cf7df3a9c8fa1cf6bca8210ca53d1eef2588e24309bda
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: -0.6
  problem_key: a7dddb6bad3bfa42
  stem: gait_m0_60_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h +0.05 m
  cost:
    total: 4638.069951754626
    torque: 4507.821916207355
    posture: 130.248035547272
  solve_time_s: 1.802744041000551
  iterations: 11
  sha256:
    gait_m0_60_h_p0_10.yaml: 2de6db1736a194ee29613fdc429eecd3ea3f0e6e5171c3a7cb67faeb1ae269ad
    gait_m0_60_h_p0_10.npz: cbea48969404435a2defb6239b08ec8aa7e2cfae70470767f4e63a18138422b5
    gait_m0_60_h_p0_10_fit.npz: fd6e679c7efbc21ccf8948c09012bf71da7e4b1f13074cc4754f97192af05a22
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: -0.4
  problem_key: dd7b066c2c8753a0
  stem: gait_m0_40_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h +0.05 m
  cost:
    total: 4564.52051202976
    torque: 4439.6306765939835
    posture: 124.88983543577639
  solve_time_s: 5.617525055000442
  iterations: 25
  sha256:
    gait_m0_40_h_p0_10.yaml: 5a1006bbcc687aa4067a457931192a8017cb2e4404d9c40538264a1fb9d83e91
    gait_m0_40_h_p0_10.npz: fae87503569dab93d5245ec0b717d416aefe31c017ca23c2d7c64258fd84f28b
    gait_m0_40_h_p0_10_fit.npz: 7d7406577bb08bfb45b69859c31d44fd0945c2c1af2b3fe2c4101fe47a36a98b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: -0.2
  problem_key: 0eb81c0790cb6492
  stem: gait_m0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h +0.05 m
  cost:
    total: 4541.919239324779
    torque: 4446.399427734701
    posture: 95.5198115900779
  solve_time_s: 1.9126598209986696
  iterations: 10
  sha256:
    gait_m0_20_h_p0_10.yaml: 3f84de89f026b4ec40f27fdc01395b817ff737ffd08bca3528ee9ffee7a66152
    gait_m0_20_h_p0_10.npz: 0c1be174de2f4a5773af1a6dc36b1e655d9251a750bf7a8b2c0adecea9694063
    gait_m0_20_h_p0_10_fit.npz: ae7516f9250ef12dfed701d48eb28f73969571fd9e7883c862f1bca22ae323fc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: 0.0
  problem_key: 3ef7e34ed53ef7d0
  stem: gait_p0_00_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h +0.05 m
  cost:
    total: 4554.107708411267
    torque: 4469.074340423716
    posture: 85.03336798755052
  solve_time_s: 1.6916491959927953
  iterations: 10
  sha256:
    gait_p0_00_h_p0_10.yaml: 25d25e57fbbf054039f90685f8330e5e105e1bab635ad6df01558bc5efb83921
    gait_p0_00_h_p0_10.npz: 9021b4dde3bb53e2e14491470be619b70b5e097c8e2aa0b9a4833d28ae9085e6
    gait_p0_00_h_p0_10_fit.npz: b6ac3a4b862e4a06b968eb43d0354019ca315126d146dfb4d83c5dd7564cb8b9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: 0.2
  problem_key: 0802a8150b4d019b
  stem: gait_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h +0.05 m
  cost:
    total: 4570.819910315806
    torque: 4474.643683428807
    posture: 96.17622688699883
  solve_time_s: 2.8626390770004946
  iterations: 9
  sha256:
    gait_p0_20_h_p0_10.yaml: 1e85ea93b606f849b196b7a0ace6e79f77bdab30a6c704a4ca5e41e913e80f70
    gait_p0_20_h_p0_10.npz: 0baa5ef3d43a9763d25ac18de04fe69bd10ca89c30fea2ec69aaefce76b682d2
    gait_p0_20_h_p0_10_fit.npz: abd1d82ab755d7f6d1c9676783c8e3b37e63e55fdff58e71e2d6a0a00dd04b22
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: 0.4
  problem_key: 78c155ef752b9a18
  stem: gait_p0_40_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h +0.05 m
  cost:
    total: 4618.847433859333
    torque: 4488.7261431548695
    posture: 130.12129070446343
  solve_time_s: 3.824183031996654
  iterations: 10
  sha256:
    gait_p0_40_h_p0_10.yaml: d853aa483148a7d1cb41a550995075ba11d5155317a9d578a1e75e22a7db3833
    gait_p0_40_h_p0_10.npz: 14a804aed63d27368a3df88deacef224efd0712ec1d82aa7babf3c30eb6a924a
    gait_p0_40_h_p0_10_fit.npz: 7cb9fe8cc0fb0eb2a0b4109212f32b58bf6a4160510922a2684f1a85fd1df723
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: 0.6
  problem_key: cf59a5b9894a512d
  stem: gait_p0_60_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h +0.05 m
  cost:
    total: 4723.848360794727
    torque: 4586.207705302937
    posture: 137.64065549179077
  solve_time_s: 2.287741031999758
  iterations: 9
  sha256:
    gait_p0_60_h_p0_10.yaml: c2f7272bdf7fe4bfe8cf754df023cba95339e50aed5b4ef25da0a9e35b7c9504
    gait_p0_60_h_p0_10.npz: 2959666ef757cb8cee98588620c62f567a7cadcf42c3e4835c15a11519f13faf
    gait_p0_60_h_p0_10_fit.npz: 374d6411cc1acb5651a736dd4c60406bd30b32d26f48f7d4bb5f5ebfa316abd3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: 0.8
  problem_key: da7d0f510977e610
  stem: gait_p0_80_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h +0.05 m
  cost:
    total: 4867.57785206826
    torque: 4725.2543141923
    posture: 142.32353787596043
  solve_time_s: 5.320603782005492
  iterations: 27
  sha256:
    gait_p0_80_h_p0_10.yaml: 09e9cf53118d67be28b03ffddaf32fecc2ff498a0d3097fb7b27cd9db4118f8f
    gait_p0_80_h_p0_10.npz: 32cea460bc02d9842f858ddaa5db25d190249ff7591688490bc664cfdf2c4ada
    gait_p0_80_h_p0_10_fit.npz: 37348d6193c2d0f22c73b6d13f1932b35ed1bc781bd26e0ab8b5c890ee18fa1d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: 1.0
  problem_key: 28ba5c4dd95b1255
  stem: gait_p1_00_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h +0.05 m
  cost:
    total: 5049.484123667329
    torque: 4901.961586642396
    posture: 147.52253702493326
  solve_time_s: 11.695078675998957
  iterations: 39
  sha256:
    gait_p1_00_h_p0_10.yaml: 0a770ec3479e97bbe331e1b605a51deb8b28d1521b7610ac1db0332f46a379ae
    gait_p1_00_h_p0_10.npz: 6709459e9631e50c1e161ae67f2ed70c5674978d57661a7e8349d9f5ccc41d86
    gait_p1_00_h_p0_10_fit.npz: 3091c9c587a7bd07727a3424b3578e32f0d1372b89574909e8da3a47408647c3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.1
  worker: vm:29666
- speed_mps: -1.0
  problem_key: 573eaa008001a249
  stem: gait_m1_00_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h -0.10 m
  cost:
    total: 4542.106966191948
    torque: 4393.124502339122
    posture: 148.98246385282698
  solve_time_s: 21.212493931001518
  iterations: 20
  sha256:
    gait_m1_00_vy_p0_10_h_m0_10.yaml: 149e2e3b741403c45bbd55bb54b5c1bf4f670b1893fd6c742228d1b8835b2fe5
    gait_m1_00_vy_p0_10_h_m0_10.npz: a384d5033e4ddf5efd9a19a6a8d0c00742e805bb02ee5dddc6e8e5c9e4c5b644
    gait_m1_00_vy_p0_10_h_m0_10_fit.npz: 258da23ca63e5acafd17e027959338664de273d749e633da30609ab036d01ac5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 4f42084e2fbd46b3
  stem: gait_m0_80_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h -0.10 m
  cost:
    total: 4402.136325443543
    torque: 4255.8895148364245
    posture: 146.24681060711828
  solve_time_s: 9.693398196999624
  iterations: 11
  sha256:
    gait_m0_80_vy_p0_10_h_m0_10.yaml: 1fb38434dc95c67d16fb66665afc6175b300ad18e7c78aa5f63000abbdfc0507
    gait_m0_80_vy_p0_10_h_m0_10.npz: 503a6ada79794547da30fd05cf33433602b30e78e4070947918f54ab2390ef2b
    gait_m0_80_vy_p0_10_h_m0_10_fit.npz: 651f6dd159893f057fc0b6dcea3704bf3fabab78c31593edb099e651287dd88e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -0.6
  problem_key: 357d0943c5e07872
  stem: gait_m0_60_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h -0.10 m
  cost:
    total: 4310.960372779449
    torque: 4167.862358308716
    posture: 143.09801447073312
  solve_time_s: 8.15688300000329
  iterations: 12
  sha256:
    gait_m0_60_vy_p0_10_h_m0_10.yaml: 104e28ba6adb0da2c9e39f374f99ef92a027c74319f68991c91e0c3010f2a49e
    gait_m0_60_vy_p0_10_h_m0_10.npz: a3b043e3e6e1816e5f838c0fece0e31829bdf03793cca949dc064cf9155f0e2e
    gait_m0_60_vy_p0_10_h_m0_10_fit.npz: 854c8c915f1d586006f8935ca12259dbdc4a135b83bef0dcb452fecac439e0f0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -0.4
  problem_key: 754ddf627c1de0d3
  stem: gait_m0_40_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h -0.10 m
  cost:
    total: 4264.947886663923
    torque: 4149.1380473582685
    posture: 115.8098393056546
  solve_time_s: 9.321367725999153
  iterations: 18
  sha256:
    gait_m0_40_vy_p0_10_h_m0_10.yaml: f33712995e48846f4600597f579322f8156a626e91cb0e17d3c4ac7746b89d0a
    gait_m0_40_vy_p0_10_h_m0_10.npz: 5c39932692825ad0cf370ef487cde33617e85c37f6f72c43f3607af0621a1e8c
    gait_m0_40_vy_p0_10_h_m0_10_fit.npz: d8eac95781f81b5e832555755c59f33e52dd9def59d3e6783c07617acde2928e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: -0.2
  problem_key: 7fd6ff94b20c6a11
  stem: gait_m0_20_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h -0.10 m
  cost:
    total: 4304.063267935946
    torque: 4226.369605372473
    posture: 77.69366256347226
  solve_time_s: 4.507404366995615
  iterations: 10
  sha256:
    gait_m0_20_vy_p0_10_h_m0_10.yaml: bc33251d2414a413e426ffbd1db40362a8bd321b52d9b4397d8f1f5b44530c5c
    gait_m0_20_vy_p0_10_h_m0_10.npz: d807ba291588107ccee88eabc59639ccd4f97c99283cb5d1eaea060552f314c3
    gait_m0_20_vy_p0_10_h_m0_10_fit.npz: f5ad2ea8012c9dd48290f11989df8c30257e01ed1883295f07a035d33db66206
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.0
  problem_key: 01a8ad23f2e1cf2f
  stem: gait_p0_00_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h -0.10 m
  cost:
    total: 4341.4354734760545
    torque: 4268.6089074135725
    posture: 72.8265660624825
  solve_time_s: 9.273975949996384
  iterations: 18
  sha256:
    gait_p0_00_vy_p0_10_h_m0_10.yaml: 4b32af0613943bdfe4a7464bb0f5c24eeb9e163b040b3ee2a14fc3de0938503d
    gait_p0_00_vy_p0_10_h_m0_10.npz: 7fc138fba8e1af9e0d2d5fe764b43ef7cfe7a14d25f7aec1cdd2f323f568e0d9
    gait_p0_00_vy_p0_10_h_m0_10_fit.npz: 7e131e6b80f9b5129a3bb2148d924d11e69e2a184a16d32835ad230d3e43c314
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.2
  problem_key: 9a549b278e652ffd
  stem: gait_p0_20_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h -0.10 m
  cost:
    total: 4360.191742666479
    torque: 4282.200967209967
    posture: 77.99077545651201
  solve_time_s: 6.552188606001437
  iterations: 11
  sha256:
    gait_p0_20_vy_p0_10_h_m0_10.yaml: e054a7b802d9b3e6a14c67140d74d7386c080f4263247f3014ed1756c25a1d52
    gait_p0_20_vy_p0_10_h_m0_10.npz: 768aec59b22458bbd4c272655b5cccdfe1cf656f330a12adec5e57ed741567d3
    gait_p0_20_vy_p0_10_h_m0_10_fit.npz: d6173a1c925ffa48a00904594f7714bd396cabdf23d4a91bb839b96def34a172
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.4
  problem_key: 8cd2fc06782be600
  stem: gait_p0_40_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h -0.10 m
  cost:
    total: 4376.6967839312
    torque: 4262.104717053501
    posture: 114.59206687769819
  solve_time_s: 5.015204850002192
  iterations: 13
  sha256:
    gait_p0_40_vy_p0_10_h_m0_10.yaml: 925c27a8730853d2eaf9ea28853491181a97765dcd167966903086c3999750e0
    gait_p0_40_vy_p0_10_h_m0_10.npz: 066085e9841d634e82a6ec8999b9d18340f29cc3767b394a21036caf5665aea8
    gait_p0_40_vy_p0_10_h_m0_10_fit.npz: 345f4aa5f4907ab04ab41fba57fa318fb5d29e126d90ac58e98f68ca7ce089eb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.6
  problem_key: 43b341297e00bc9a
  stem: gait_p0_60_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h -0.10 m
  cost:
    total: 4477.371177351901
    torque: 4339.819340994976
    posture: 137.55183635692356
  solve_time_s: 11.003021381999133
  iterations: 11
  sha256:
    gait_p0_60_vy_p0_10_h_m0_10.yaml: 91b4df3207207225e8da8eb0c6135e51ff4469ef7f5b755db1a61c4013bc661e
    gait_p0_60_vy_p0_10_h_m0_10.npz: 40331d3635c3031601618700bc84793844794676b5355fb0a398d521e7c9d374
    gait_p0_60_vy_p0_10_h_m0_10_fit.npz: cb62ce9aedda1a81261b29241f19b3ebdb2157da1a5260167a92758a9843f14b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.8
  problem_key: 2a86d76768cb7e52
  stem: gait_p0_80_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h -0.10 m
  cost:
    total: 4615.829164284054
    torque: 4475.742746360249
    posture: 140.0864179238045
  solve_time_s: 7.452166370996565
  iterations: 10
  sha256:
    gait_p0_80_vy_p0_10_h_m0_10.yaml: e8538f49145458d6f971f5835b60f0b507ff5c04d456cceea9959dd415a56c9f
    gait_p0_80_vy_p0_10_h_m0_10.npz: 85a1e12e8a8b0c422ab89d43a7a01695602750eb09e85eb71219184ac9d4083c
    gait_p0_80_vy_p0_10_h_m0_10_fit.npz: 8df2a105d4c1c911c1fb47377683bd91d0e513c27f40416b3562335018a1b6a7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 1.0
  problem_key: a58d6c710e363b73
  stem: gait_p1_00_vy_p0_10_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h -0.10 m
  cost:
    total: 4784.471649114745
    torque: 4642.785115562662
    posture: 141.6865335520817
  solve_time_s: 9.394965876999777
  iterations: 10
  sha256:
    gait_p1_00_vy_p0_10_h_m0_10.yaml: 40679916fca0dc1713a1828757e1ffd9aebdb00baefa0298e9d303c3099e47c5
    gait_p1_00_vy_p0_10_h_m0_10.npz: 887255ed5a607a9eb9f3921e00f68ae93617b1d01bfb6be2cc2082d4e96c6ca7
    gait_p1_00_vy_p0_10_h_m0_10_fit.npz: aa199e27b55960251c472378c63a626081f23b09e7181507f6844145673d3576
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.1
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: -1.0
  problem_key: 8398f8f3766657bd
  stem: gait_m1_00_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h -0.05 m
  cost:
    total: 4279.811031045536
    torque: 4138.343084562628
    posture: 141.4679464829078
  solve_time_s: 5.2848565009990125
  iterations: 15
  sha256:
    gait_m1_00_vy_p0_10_h_m0_05.yaml: b826dd9e681f6095e8d804ef7dfdf3f7088e3865d70c15fd83e20c4c4e3eb2dd
    gait_m1_00_vy_p0_10_h_m0_05.npz: 6699d05f8a67a821d7826a49c31129b6fcd6fed716cba227418de54ed867437d
    gait_m1_00_vy_p0_10_h_m0_05_fit.npz: 4efc6afa367f56cb9fb39870eb30ba7f30e682620474a3c4ca6613e5abe9183d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 44218b764be6ba36
  stem: gait_m0_80_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h -0.05 m
  cost:
    total: 4134.953749923896
    torque: 3995.8053094654297
    posture: 139.1484404584662
  solve_time_s: 5.398743824000121
  iterations: 12
  sha256:
    gait_m0_80_vy_p0_10_h_m0_05.yaml: 9c68185632975d331494cb18dd55e6d8451030c88692a252cb4c11a1ee8dbe9c
    gait_m0_80_vy_p0_10_h_m0_05.npz: 306b50d51c46389f187a81e8679a8b57604fe9f63d639cfa7d662d8d7cf8df69
    gait_m0_80_vy_p0_10_h_m0_05_fit.npz: f06055505e1855cead446db32bd81918c2cd8aca071f706c5157071b1288c872
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: -0.6
  problem_key: d3334d46556d67c0
  stem: gait_m0_60_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h -0.05 m
  cost:
    total: 4037.578349484712
    torque: 3901.1130245900795
    posture: 136.46532489463243
  solve_time_s: 14.9837730069994
  iterations: 14
  sha256:
    gait_m0_60_vy_p0_10_h_m0_05.yaml: 348b1a3edf9386f00ebef7331a6fdd5bd888b527f4af199453ffcea680b8cc49
    gait_m0_60_vy_p0_10_h_m0_05.npz: 76ceb8284bd15b8e3224e9cb257b73e1a61af0fec15a8ab3245e82fa50513f11
    gait_m0_60_vy_p0_10_h_m0_05_fit.npz: c473f03f3f0163075e9aee65a99c47372e25d34e7f172a89a8ca153cb526d372
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: -0.4
  problem_key: 68e6ee1270cc6bc4
  stem: gait_m0_40_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h -0.05 m
  cost:
    total: 3985.620318214871
    torque: 3875.1621639835685
    posture: 110.4581542313021
  solve_time_s: 7.11959402699722
  iterations: 15
  sha256:
    gait_m0_40_vy_p0_10_h_m0_05.yaml: af0598bc0c42ba70752f48d62eebb9f1004316fa0dc0d6fd5f25ee3bc8cd38d3
    gait_m0_40_vy_p0_10_h_m0_05.npz: 5d518718a5844294c628128b7b7f2b7c6e0ca91831f1e0a9c5ad1d7116a2f689
    gait_m0_40_vy_p0_10_h_m0_05_fit.npz: 48ad67f2ac115a2644c26176a4ffe2ea2221adfbb8e88ca0e8565cca3791d4de
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: -0.2
  problem_key: b233073b8d8e4e09
  stem: gait_m0_20_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h -0.05 m
  cost:
    total: 4019.2128108580573
    torque: 3945.1906844962864
    posture: 74.02212636177087
  solve_time_s: 5.918952051993983
  iterations: 10
  sha256:
    gait_m0_20_vy_p0_10_h_m0_05.yaml: 2f2923bcb1fcb1308926c85d50dc94accb4e597f6db36065b0848d8d9a358b1b
    gait_m0_20_vy_p0_10_h_m0_05.npz: 92d3a1ce77cf36cc53e5e27d9be538ee8a88993b57570dd72177c2846d3c57e0
    gait_m0_20_vy_p0_10_h_m0_05_fit.npz: 436a8c4160639037af75d08733df2098e43fd9f73b7c3520a124dfc7e9f44641
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.0
  problem_key: e8a4d8409ca42e28
  stem: gait_p0_00_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h -0.05 m
  cost:
    total: 4051.4558011703502
    torque: 3981.7051979260405
    posture: 69.75060324431026
  solve_time_s: 5.307017891995201
  iterations: 10
  sha256:
    gait_p0_00_vy_p0_10_h_m0_05.yaml: be92abea3d922edb0ccdaf4b7b7b8eb0d2cd914d8b4805ae4f63db0715729b62
    gait_p0_00_vy_p0_10_h_m0_05.npz: 1229e531f5854513e9155cdde1f8463f2fa8d80057a4ddc7cbcf437b9970e830
    gait_p0_00_vy_p0_10_h_m0_05_fit.npz: 39abdd7eccde3b96b47e37f4250938b167f78028c6fd3ee497d10a0c18ea317d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.2
  problem_key: dad852b555216a28
  stem: gait_p0_20_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h -0.05 m
  cost:
    total: 4065.817106460823
    torque: 3990.460490401485
    posture: 75.35661605933876
  solve_time_s: 5.277141379003297
  iterations: 11
  sha256:
    gait_p0_20_vy_p0_10_h_m0_05.yaml: c81b6632e0bc37e33cfed75aa015ae32fe3ed882f53f14c273bdffb58043ebaa
    gait_p0_20_vy_p0_10_h_m0_05.npz: 5fef2db7ef017329646670122453634a9bf9f32b21323babb26ecaf42b8eb113
    gait_p0_20_vy_p0_10_h_m0_05_fit.npz: 31b26bb90f68328df28caf5701555b100ec2c3cde39490159d151895de2343c8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.4
  problem_key: 3bdb2655d2363b60
  stem: gait_p0_40_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h -0.05 m
  cost:
    total: 4077.666202210742
    torque: 3965.8832728941406
    posture: 111.7829293166013
  solve_time_s: 11.194821299999603
  iterations: 15
  sha256:
    gait_p0_40_vy_p0_10_h_m0_05.yaml: c38b35f2cbfcaea89f7c544cb7052e75a59a94ad2560e224a7a27194e7c37de6
    gait_p0_40_vy_p0_10_h_m0_05.npz: 08456ec506cba734cc855a918c00f88467a32c4034d4c75ebe20bba4b144a71a
    gait_p0_40_vy_p0_10_h_m0_05_fit.npz: 27c06e8ab132438442d6955a82a15f439f87aaf0eaff4d32d0c335550ccf480e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.6
  problem_key: f63990f94df33d74
  stem: gait_p0_60_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h -0.05 m
  cost:
    total: 4174.594988294829
    torque: 4038.8166364178423
    posture: 135.77835187698622
  solve_time_s: 10.82083261400112
  iterations: 11
  sha256:
    gait_p0_60_vy_p0_10_h_m0_05.yaml: fdf2e9569e42860d14f25aaf8fa83fd317eb2a1c19929ce069c67cd90d7146b1
    gait_p0_60_vy_p0_10_h_m0_05.npz: 16d1a032b7110a2b0a2c0705b52a9eb80ea02f62289ebce41d04d4cc16a10da3
    gait_p0_60_vy_p0_10_h_m0_05_fit.npz: ab3421396f51bdebc08e69dbbc02ad575a31db2ab85743b7bc2dde954bffc6d5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.8
  problem_key: 16b67251a438ecd7
  stem: gait_p0_80_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h -0.05 m
  cost:
    total: 4310.905652606263
    torque: 4171.890254709231
    posture: 139.01539789703216
  solve_time_s: 6.973330884000461
  iterations: 10
  sha256:
    gait_p0_80_vy_p0_10_h_m0_05.yaml: 0bf75ae6b1bc073cd25f378b7e855261716e30acba8426bb2b4c20784df19459
    gait_p0_80_vy_p0_10_h_m0_05.npz: 4f00fa06f6c5dbff753b9b4edd4cf7d9e4f6bb9ee14d9ef2c295887ae69c9cc6
    gait_p0_80_vy_p0_10_h_m0_05_fit.npz: 83cec1f3f2abe38e493cc3d2fd186d7a5bd8e6d3e255609472b4a580fd23d310
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 1.0
  problem_key: 97b1959626078ba9
  stem: gait_p1_00_vy_p0_10_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h -0.05 m
  cost:
    total: 4478.445982509278
    torque: 4337.358736268758
    posture: 141.08724624051933
  solve_time_s: 4.773481828000513
  iterations: 10
  sha256:
    gait_p1_00_vy_p0_10_h_m0_05.yaml: 99e53fec224f8b49222b893ea2a446d40b334300921f3a7759cf63bad7f600fb
    gait_p1_00_vy_p0_10_h_m0_05.npz: f16f2b6a960123d0c2d330a18000366a5276bcde146fe62d6431aa81be29ec5c
    gait_p1_00_vy_p0_10_h_m0_05_fit.npz: 2beb5d92ec5741cf7d09f639140304b34857cdfb39792d4b69ba14650a5882ff
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.1
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: -1.0
  problem_key: aa7e713a0d6b9c09
  stem: gait_m1_00_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s
  cost:
    total: 4046.2726677131436
    torque: 3910.87236046784
    posture: 135.40030724530408
  solve_time_s: 7.731663790000312
  iterations: 13
  sha256:
    gait_m1_00_vy_p0_10.yaml: c8f1962411ac09fb015636447d577dc1f1fa32599f22f07309d4c97114d5b13a
    gait_m1_00_vy_p0_10.npz: d8faf3d2100186a499d0b85e318b734fb046554f3faee334f8e55932511001e8
    gait_m1_00_vy_p0_10_fit.npz: 0be4afd4f0847ce623de5779e4daf69c338b245963046b42720f8a2311cf3f13
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 5b88df2ff052b1fb
  stem: gait_m0_80_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 3884.6218963817355
    torque: 3749.3724254887325
    posture: 135.24947089300338
  solve_time_s: 17.700931357001537
  iterations: 17
  sha256:
    gait_m0_80_vy_p0_10.yaml: eec4ce9b334df8c70141ae5620a7605929eb83a0295bb190c992fd38cc68ee61
    gait_m0_80_vy_p0_10.npz: e2f1810766ce44b0ed55d6f5b64aa0d8da912693107a36f3c59dd3f60ea587df
    gait_m0_80_vy_p0_10_fit.npz: 42f29acc5d08991f9c6ff0fbf82dbfe13ca5a8011390ef4cc16b97f7b2aa23d7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:29669
- speed_mps: -0.6
  problem_key: d72cac58f4c44e32
  stem: gait_m0_60_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 3768.2073854844734
    torque: 3635.621578792867
    posture: 132.58580669160656
  solve_time_s: 8.681793950003339
  iterations: 14
  sha256:
    gait_m0_60_vy_p0_10.yaml: 61cc3f67d419bc5091ebdfa4d7fbfb26a322a36c5db9cd72f4a0f95de50b5323
    gait_m0_60_vy_p0_10.npz: 2a6df28f9b0c75457983b24ac3088e50621229dfed0425c5eda4cc3894ec2fb7
    gait_m0_60_vy_p0_10_fit.npz: 93cb601752c3aca1755c92350dfb88f58901469369af95d1de91b2615b620eb1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:29669
- speed_mps: -0.4
  problem_key: fb87437a36125e14
  stem: gait_m0_40_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 3704.6664743426027
    torque: 3600.997776595272
    posture: 103.6686977473309
  solve_time_s: 14.651746294999612
  iterations: 23
  sha256:
    gait_m0_40_vy_p0_10.yaml: bad791b857e482a3aa3c6bdb4406f86222a8fb6d295364792d0d7d656d381ac1
    gait_m0_40_vy_p0_10.npz: bd9505ef2509ca0c2199eed9d5350b639185823e8a1707a1b1438a8b517e80af
    gait_m0_40_vy_p0_10_fit.npz: c48c031945b1d6f8b0b1da6439939492c84c747769a0c61ca6f351d8fb6a45c7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: -0.2
  problem_key: a06d48a894f715c6
  stem: gait_m0_20_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 3732.110963396074
    torque: 3666.3572983235094
    posture: 65.75366507256471
  solve_time_s: 13.151469928001461
  iterations: 17
  sha256:
    gait_m0_20_vy_p0_10.yaml: ce36365c647b173efb9c8812cabb8f7038b2996758f95505e78f65fbea22492e
    gait_m0_20_vy_p0_10.npz: 7a4d9cac4e9097e695448dea473900b1887541d566d0da6f1c09f3087eed48fc
    gait_m0_20_vy_p0_10_fit.npz: 431b38dbf02a207062fa2e84a28806322fe91017f4a46f2e3d3026827965d801
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.0
  problem_key: ded17c9d701360b8
  stem: gait_p0_00_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3757.886204578497
    torque: 3697.294231079197
    posture: 60.59197349930041
  solve_time_s: 10.242573857001844
  iterations: 13
  sha256:
    gait_p0_00_vy_p0_10.yaml: 077110cdbc04c87693f30da293ba7d88c5cfe5c483d1d298a9429c298583e2ca
    gait_p0_00_vy_p0_10.npz: c3e7182c3a49e75edd3ee9577c4d51b86d6bef6ebfe98dcfbfb9681ba48cfd87
    gait_p0_00_vy_p0_10_fit.npz: 0e0dc75ff3d9cc904c5497824995b5b2ab6dc78a710041bd68dbd562f30eb029
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.2
  problem_key: 0e0de8444d939eed
  stem: gait_p0_20_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 3763.380115719231
    torque: 3697.503969160138
    posture: 65.87614655909334
  solve_time_s: 3.636673854998662
  iterations: 13
  sha256:
    gait_p0_20_vy_p0_10.yaml: 36a30034c9ce441b50c899272cc578ae94b228519b3471437deaaddf86d9ce2d
    gait_p0_20_vy_p0_10.npz: e0443bae583b3f113df8372f0d3c4b642d6885b2bc414854a521b1fe1d5a75e1
    gait_p0_20_vy_p0_10_fit.npz: f806efcdf80c3ff738716b46f7ae439866de02529faae4de828eab72391614e9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.4
  problem_key: bb12d779f51394a2
  stem: gait_p0_40_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 3765.107731851799
    torque: 3663.0732160439475
    posture: 102.03451580785216
  solve_time_s: 7.974004651005089
  iterations: 15
  sha256:
    gait_p0_40_vy_p0_10.yaml: 20e45b9ba136281cecf1980295baeb978ac51327a11fc4fef269763e76b3b5e5
    gait_p0_40_vy_p0_10.npz: 32029265979b97583bddbfd73f8340b658288ab30383ad4884a95f2b1ceaaf56
    gait_p0_40_vy_p0_10_fit.npz: 7bc109f2f8f70a66bd98fbcee65e612d4d2683e3a13f930567d42558ab8f6f66
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.6
  problem_key: 4caebd2d5384c2c0
  stem: gait_p0_60_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 3861.0198185051986
    torque: 3731.430290963231
    posture: 129.58952754196736
  solve_time_s: 11.18688524600293
  iterations: 14
  sha256:
    gait_p0_60_vy_p0_10.yaml: 7312c06ce8d67916cd3cc625cbe0d237de4f4e0e64981eabdd4562360cfcc163
    gait_p0_60_vy_p0_10.npz: 726a351b3aff08b2537bb7a6a433eabb2a922c285d11419a84996c7a45573260
    gait_p0_60_vy_p0_10_fit.npz: e94fb946e3dd545c3ca8a874e94c2499ec80c73aa53174d826463f36ce3ade70
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.8
  problem_key: 913d814ea8d2766f
  stem: gait_p0_80_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 4010.482940182539
    torque: 3876.5064498389993
    posture: 133.97649034353998
  solve_time_s: 7.120255474997975
  iterations: 10
  sha256:
    gait_p0_80_vy_p0_10.yaml: a3269602c8a992c239f2a2b70cd1a13506bc508ee621f61388d54537f04f0364
    gait_p0_80_vy_p0_10.npz: c5afdc8004a643bd0c7902e25377732a70415a0b284a0b2b260119437d9f84c0
    gait_p0_80_vy_p0_10_fit.npz: 815a60f3c803b8e41421a098cbd644af816ea891ea2cba4e87a2b58add86d063
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 1.0
  problem_key: 7e45f8c3d7e27bad
  stem: gait_p1_00_vy_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s
  cost:
    total: 4199.586550103074
    torque: 4061.2748923081335
    posture: 138.3116577949399
  solve_time_s: 5.65025277499808
  iterations: 10
  sha256:
    gait_p1_00_vy_p0_10.yaml: 83feef036b2c532941faf059b6849a9965916da74c30a350c9134e5dd01dcfa8
    gait_p1_00_vy_p0_10.npz: 55062ce3bfa885f92d625b734ad8281d8120208b3c00390e04687b619f4028ac
    gait_p1_00_vy_p0_10_fit.npz: 411b565a0a6401ce9f0a3c5b2ae3b2b07880332747112243fce6c783e9da3492
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.1
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: -1.0
  problem_key: 55c3c578208ccc77
  stem: gait_m1_00_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h +0.05 m
  cost:
    total: 4488.943906390293
    torque: 4353.844836721577
    posture: 135.09906966871569
  solve_time_s: 19.389455060998444
  iterations: 40
  sha256:
    gait_m1_00_vy_p0_10_h_p0_05.yaml: 28b1904ea1714df24493a850f857513546684e3123ceb509a2d87f741a0ba5c9
    gait_m1_00_vy_p0_10_h_p0_05.npz: 858b838188ca5b6a5505f31fc6b83577f7e73ce49ad3fef6d01dddc69334e0b7
    gait_m1_00_vy_p0_10_h_p0_05_fit.npz: 7962cac22f20a5c1fb97b234dad3fa138a88f53fed578067eaa69f6a156f4879
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 4c39620888120b65
  stem: gait_m0_80_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h +0.05 m
  cost:
    total: 4332.437504912865
    torque: 4197.411975595406
    posture: 135.02552931745862
  solve_time_s: 35.6494188459983
  iterations: 30
  sha256:
    gait_m0_80_vy_p0_10_h_p0_05.yaml: 2efc8c7ae0052da4d339c210949f2aa23ddcc5ca278aa7070e90073c3ac55e8c
    gait_m0_80_vy_p0_10_h_p0_05.npz: b557d7481c06bda8fb3f87013bd6fac049bc9ff2cf1a2961913d403a87e89540
    gait_m0_80_vy_p0_10_h_p0_05_fit.npz: b0ef4663d65a232e8801d94e2850cac0c66dd3c61956a65d52807e709953ded1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:29669
- speed_mps: -0.6
  problem_key: ef3827b4434872cb
  stem: gait_m0_60_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h +0.05 m
  cost:
    total: 4219.372973180164
    torque: 4086.1809712752447
    posture: 133.19200190491935
  solve_time_s: 7.065314296996803
  iterations: 12
  sha256:
    gait_m0_60_vy_p0_10_h_p0_05.yaml: 25fdf1e916564bfb209a5f6851dea317c9e391bb838b5b91a002d754434223f4
    gait_m0_60_vy_p0_10_h_p0_05.npz: 5c6938232e33058737f26654daf25d3e2fe688c5ad7acd992af0e15b4ab94421
    gait_m0_60_vy_p0_10_h_p0_05_fit.npz: a5fc2ee22ca74c9cd6cde31563a9e46163dabb2b11e1fef43ce23b7bf833a49b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: -0.4
  problem_key: 32cbbe7bfe17a14d
  stem: gait_m0_40_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h +0.05 m
  cost:
    total: 4150.785373466981
    torque: 4039.086597497255
    posture: 111.69877596972492
  solve_time_s: 12.163693301998137
  iterations: 16
  sha256:
    gait_m0_40_vy_p0_10_h_p0_05.yaml: ca8cd705339aeec9f3335fcc7bcab326481c6a71023a2b987ecac978a2209cc7
    gait_m0_40_vy_p0_10_h_p0_05.npz: 5267ad0167f782c0900dee1d64c5564109ec284347493ed4cc48123ae5e821d7
    gait_m0_40_vy_p0_10_h_p0_05_fit.npz: dd865df4cc5a9249f5fc2d118b7bd423e4db41f5b6ce660cdc0085d8fba4102a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: -0.2
  problem_key: 0f85357db235724f
  stem: gait_m0_20_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h +0.05 m
  cost:
    total: 4165.973327416222
    torque: 4091.0750136358383
    posture: 74.89831378038343
  solve_time_s: 8.9292174949951
  iterations: 12
  sha256:
    gait_m0_20_vy_p0_10_h_p0_05.yaml: d1e8d5ec8c2fca0e911a543ec8d01f61d5d93edf13a781cc425f8bee3be4d2c1
    gait_m0_20_vy_p0_10_h_p0_05.npz: b700135011d6abd808dbb658c915d75f9864300ffe793b641cb63462e271d4f6
    gait_m0_20_vy_p0_10_h_p0_05_fit.npz: faf070b89e94a6474f223463db71000656d6c9c2d91d11d5d7bab6b7ee6852cf
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.0
  problem_key: 744c55e7c943bb57
  stem: gait_p0_00_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h +0.05 m
  cost:
    total: 4186.907406343025
    torque: 4117.255113468725
    posture: 69.65229287430049
  solve_time_s: 3.4525545629949193
  iterations: 9
  sha256:
    gait_p0_00_vy_p0_10_h_p0_05.yaml: 2ef89f6213cf7ed6eba435469efb06d51a30d060dc33f502a71ccc5db5801155
    gait_p0_00_vy_p0_10_h_p0_05.npz: d78835160db323fc43272ad7811ba1c53d53483fe9f756f95595f69b632d8fd0
    gait_p0_00_vy_p0_10_h_p0_05_fit.npz: 5f76cdbec2b6621f2fe4b5836d2eec01199e66032250c24fe9fc07a1a9192cbd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.2
  problem_key: 70651d1ee55996bb
  stem: gait_p0_20_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h +0.05 m
  cost:
    total: 4194.686798087645
    torque: 4119.872033110394
    posture: 74.81476497725095
  solve_time_s: 4.417698106000898
  iterations: 9
  sha256:
    gait_p0_20_vy_p0_10_h_p0_05.yaml: 4c3ed219850d6cf1325746d8382d423b82dc231ae9c9f807a19fc05f93dc0711
    gait_p0_20_vy_p0_10_h_p0_05.npz: 0e53edca2aee5682fda6218fc7ddf0bcb78edba4b4b96c37450d46c04ba9b684
    gait_p0_20_vy_p0_10_h_p0_05_fit.npz: 46f34e57ab92890f0328448a6dac61d38d071f88fa97f44fae5ae823dc37af3f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.4
  problem_key: 9a880e581b140c2c
  stem: gait_p0_40_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h +0.05 m
  cost:
    total: 4205.7618256650785
    torque: 4093.869659859407
    posture: 111.8921658056711
  solve_time_s: 12.394695429000421
  iterations: 16
  sha256:
    gait_p0_40_vy_p0_10_h_p0_05.yaml: 0aa81afd7d49917a0b92481fe0f008b9c1e76ec773bbddcb361970a396cd1e4a
    gait_p0_40_vy_p0_10_h_p0_05.npz: a6ef76567fed3ba942cc4a025a7be812d0e0334284236eec6211ec8efd6308da
    gait_p0_40_vy_p0_10_h_p0_05_fit.npz: bd971fae014a7b082d256c5e7906e7caee09397777af5254605b248bdff33c60
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.6
  problem_key: 787ee16c11ca4154
  stem: gait_p0_60_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h +0.05 m
  cost:
    total: 4303.979185541269
    torque: 4168.361784705437
    posture: 135.61740083583206
  solve_time_s: 3.975899994999054
  iterations: 11
  sha256:
    gait_p0_60_vy_p0_10_h_p0_05.yaml: 042cb9f5f25faabbc83d11bfdbc0560ed973a0cd160a2fca42dbcbfde2ec9818
    gait_p0_60_vy_p0_10_h_p0_05.npz: ee672a30e8d20e0de37bff91cf1ef4e085a690b52ef4cb35d191e50b9bb81526
    gait_p0_60_vy_p0_10_h_p0_05_fit.npz: 4b6544a6febc1753d9df718fc0d32f3e4b40866b1bed7c1049fe7ca2a385a416
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.8
  problem_key: 1f9df7d08ce1c24e
  stem: gait_p0_80_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h +0.05 m
  cost:
    total: 4448.0106089803685
    torque: 4307.312162269996
    posture: 140.69844671037208
  solve_time_s: 13.401358736002294
  iterations: 14
  sha256:
    gait_p0_80_vy_p0_10_h_p0_05.yaml: 6be18440222c89d4b7efc4c7b40819c8731d2b3b5ffdfc2969d33f90068dd318
    gait_p0_80_vy_p0_10_h_p0_05.npz: 7df860a56649744d070c4fb6e2e81bb512dda2682fa62c7135fb6b57aace4ecc
    gait_p0_80_vy_p0_10_h_p0_05_fit.npz: 4b31d7ab7e7c16ed65cf43929448ddc3178781e20de7ca81ccdeda9014f2ab0a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 1.0
  problem_key: fe65cc08f19555c5
  stem: gait_p1_00_vy_p0_10_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h +0.05 m
  cost:
    total: 4631.170108811657
    torque: 4485.55123598733
    posture: 145.61887282432662
  solve_time_s: 5.295592426002258
  iterations: 10
  sha256:
    gait_p1_00_vy_p0_10_h_p0_05.yaml: aaeeb4f06799624e8df87c11fe9e0867dcb30fcf011cb7ec17471d36b0cec6e2
    gait_p1_00_vy_p0_10_h_p0_05.npz: 0102b6883e16f1d0aaa2c0fd01700d936176b69e371cc732e9b7293100c34491
    gait_p1_00_vy_p0_10_h_p0_05_fit.npz: 168bf43d018503e9c7d7624d19c633dc95e387e8e7f6f01808d9c685ec9288d3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.1
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: -1.0
  problem_key: fcf135db01f31a1b
  stem: gait_m1_00_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, h +0.10 m
  cost:
    total: 4912.144481380637
    torque: 4777.7052346135115
    posture: 134.4392467671256
  solve_time_s: 34.978931446996285
  iterations: 45
  sha256:
    gait_m1_00_vy_p0_10_h_p0_10.yaml: c958c3311f125b1fe6f66540eb82094bfa0b1795165202c8ffaaa1c4f56d9ac1
    gait_m1_00_vy_p0_10_h_p0_10.npz: 81f2ed27d74162409f3747f08ececa0dc6e28687bf0b66cc16eea8748c59190c
    gait_m1_00_vy_p0_10_h_p0_10_fit.npz: b12d4115ab6fc0e9ab55a590adae1d3e6a54897041e038deeb2db6d99666fdc8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 10ba8f265deaa8af
  stem: gait_m0_80_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, h +0.10 m
  cost:
    total: 4760.324311708688
    torque: 4626.336984069336
    posture: 133.9873276393524
  solve_time_s: 5.778213659999892
  iterations: 11
  sha256:
    gait_m0_80_vy_p0_10_h_p0_10.yaml: 628a8d59fba96fcde613f04282d85e71f173d4162e6fc4aab19209d785ed8892
    gait_m0_80_vy_p0_10_h_p0_10.npz: 23d6fb60cfa7b200650da40b9ad999e2c8dc62bf16fa101337c2d85bdd881e54
    gait_m0_80_vy_p0_10_h_p0_10_fit.npz: a69e04ee7985e72f47c90aac363dd35f896b2e6f1cd2272a532fc62323b5490d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:29669
- speed_mps: -0.6
  problem_key: 9a029e234056514b
  stem: gait_m0_60_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, h +0.10 m
  cost:
    total: 4649.38241699589
    torque: 4516.010519437512
    posture: 133.37189755837707
  solve_time_s: 10.975675877001777
  iterations: 13
  sha256:
    gait_m0_60_vy_p0_10_h_p0_10.yaml: 280db0e8571cb310f6310071c5648eab5b2e74609684beb43d5e3581fd1d35e9
    gait_m0_60_vy_p0_10_h_p0_10.npz: ab921af931411a138ba6550b7b71c364207de0e60ac1fd6f62fb8b7747617895
    gait_m0_60_vy_p0_10_h_p0_10_fit.npz: 5c48c99d9d7cf6a58f4840110522c2f8d868fe5b23e9ca10ad16ee76304766f9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: -0.4
  problem_key: a9de2c2182c90c1c
  stem: gait_m0_40_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, h +0.10 m
  cost:
    total: 4583.373261259334
    torque: 4468.915884935843
    posture: 114.45737632349214
  solve_time_s: 18.92054579500109
  iterations: 23
  sha256:
    gait_m0_40_vy_p0_10_h_p0_10.yaml: 2cb1cc9858335ed84160580cf86876971add4871fb64eef2fbfe0aae96d90133
    gait_m0_40_vy_p0_10_h_p0_10.npz: cd692aac72b8b345e03d82f8407ab227ac242b45c102641b45e3cd2e105857b1
    gait_m0_40_vy_p0_10_h_p0_10_fit.npz: afa09a85e5bcc58894c4e4d7225adee6275ccd9a3afcbb1abd8c2897e8d84d7d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: -0.2
  problem_key: bc70d9c18fd31f45
  stem: gait_m0_20_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, h +0.10 m
  cost:
    total: 4594.472826679187
    torque: 4515.8133635886115
    posture: 78.6594630905756
  solve_time_s: 7.1597114780015545
  iterations: 12
  sha256:
    gait_m0_20_vy_p0_10_h_p0_10.yaml: 4babb001e76e54f1ede8bed04e3456b8ca3a27a5a8673b5f61c0cc927db2b42f
    gait_m0_20_vy_p0_10_h_p0_10.npz: 7b8f842c74023b5aa88cdea1f8425cdd1c256357e76f32cc3724f2fad9acc1b5
    gait_m0_20_vy_p0_10_h_p0_10_fit.npz: 3343d0e9560156bccd36c5555244053cd11a73a949ec3dbac6ddbbcdd1ff7db5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.0
  problem_key: 241e1d6f7d5e7646
  stem: gait_p0_00_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, h +0.10 m
  cost:
    total: 4615.775364658188
    torque: 4542.096860729358
    posture: 73.67850392882929
  solve_time_s: 48.72387794699898
  iterations: 88
  sha256:
    gait_p0_00_vy_p0_10_h_p0_10.yaml: b77c4310e139f97fb867d74006f324c2f815cf53408f25d5e5cf1e1ca082c08c
    gait_p0_00_vy_p0_10_h_p0_10.npz: bed3ea37dc209f7b12292fef5c58998479f97d2811237fcba5e5bcfa04f61778
    gait_p0_00_vy_p0_10_h_p0_10_fit.npz: 612a14e79cf19549a444ab528f8315c0a9e391393eb64696fa90bec2df516f79
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.2
  problem_key: 895ddddf58846e5f
  stem: gait_p0_20_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, h +0.10 m
  cost:
    total: 4624.526543212221
    torque: 4544.8841548260125
    posture: 79.64238838620943
  solve_time_s: 6.6787815499992575
  iterations: 9
  sha256:
    gait_p0_20_vy_p0_10_h_p0_10.yaml: 5a1d49ff29a35e9736e89f68cda2a3f240dc25ab8cbbac470d7c07b7468bfcf1
    gait_p0_20_vy_p0_10_h_p0_10.npz: 208fd29670bccdc5f7c1b27038e99d878087bf1b821f5c68bd88b113b9688a84
    gait_p0_20_vy_p0_10_h_p0_10_fit.npz: 02572c97eb3a60761bf56990db98bf30e29828c7d8b9c0a6ceac966e6e080eb6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.4
  problem_key: 790f6f56f047813e
  stem: gait_p0_40_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, h +0.10 m
  cost:
    total: 4638.973879726938
    torque: 4520.307064897148
    posture: 118.66681482979084
  solve_time_s: 12.066314460003923
  iterations: 14
  sha256:
    gait_p0_40_vy_p0_10_h_p0_10.yaml: cdee95ce74b5803319f5e11087ae887012cd4591dab4d0b26c3029e0ba8eac69
    gait_p0_40_vy_p0_10_h_p0_10.npz: f891e9357a506638afcea2d575ea475482daad927b5c6f81cd5bfb54a7a5b1d9
    gait_p0_40_vy_p0_10_h_p0_10_fit.npz: d16fbb2972184e814d8084ef0cc8c25a5d5f0d1f510ce22ab7b12ae0129c802a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.6
  problem_key: 9a50237ad796d177
  stem: gait_p0_60_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, h +0.10 m
  cost:
    total: 4736.607611846857
    torque: 4595.1988642521865
    posture: 141.40874759467118
  solve_time_s: 8.173688136004785
  iterations: 11
  sha256:
    gait_p0_60_vy_p0_10_h_p0_10.yaml: 760cf2e1e228fd0a710f0567e4625ffc81c367d30982b59cffb2405c7dad4d0e
    gait_p0_60_vy_p0_10_h_p0_10.npz: 90b6b3184eb9fd7dac226982465c363c801d2c390c741e9490bd69af4b85527e
    gait_p0_60_vy_p0_10_h_p0_10_fit.npz: acd3f938de1c1c24a07c257b91ab5ec1a2e74f690315817251f1bed99d6d186b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.8
  problem_key: c19a080b7eeddaaf
  stem: gait_p0_80_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, h +0.10 m
  cost:
    total: 4878.737675664168
    torque: 4731.595979808915
    posture: 147.14169585525374
  solve_time_s: 5.375256220002484
  iterations: 10
  sha256:
    gait_p0_80_vy_p0_10_h_p0_10.yaml: 81825450b3c0515f441d5a8e49b1baee3e3ab14c9d04c2eefb0c9d912f77d7c4
    gait_p0_80_vy_p0_10_h_p0_10.npz: 9e2c255e07dd92a30285e882b861559d41fce3d4160909f3486fd99bab26f298
    gait_p0_80_vy_p0_10_h_p0_10_fit.npz: 371d9a3e119f6605b2c8aad1fe43ff70b89e8c1da6c98f42f53c9f880b5393a3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 1.0
  problem_key: 5eaf934336ee449e
  stem: gait_p1_00_vy_p0_10_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, h +0.10 m
  cost:
    total: 5060.021141073836
    torque: 4907.41066907278
    posture: 152.6104720010562
  solve_time_s: 10.162523510000028
  iterations: 11
  sha256:
    gait_p1_00_vy_p0_10_h_p0_10.yaml: 67cf35c77b7420bd31e9b61d860854012190b611942bf9a6cd84bbd5d152d48c
    gait_p1_00_vy_p0_10_h_p0_10.npz: de88e6056a6c6edd17be539ec7fbe11b1441eefaf3b959a2a0d718c27a6c0c5e
    gait_p1_00_vy_p0_10_h_p0_10_fit.npz: 88736924fcc6d17c752ea9bc82599af82ccc83c10dcfc52ac97aa5b1f918b4a6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.1
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: -1.0
  problem_key: c2ddb5be8ff29b69
  stem: gait_m1_00_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4571.378177588922
    torque: 4407.889670998546
    posture: 163.48850659037632
  solve_time_s: 18.988644570999895
  iterations: 22
  sha256:
    gait_m1_00_vy_p0_20_h_m0_10.yaml: 89556bc96c178427cd7d3028b93617ada269e6aaa987d8e0b40950263de05cf5
    gait_m1_00_vy_p0_20_h_m0_10.npz: 9aeb2024e66432cf3d2fce569b3c5bdad6af6e4c2767d7015bb51157103f6bce
    gait_m1_00_vy_p0_20_h_m0_10_fit.npz: 93ea10f12b99184fc7302493f4ad6a97915215439e307bd2ba71fe8cac3da34b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 6cfabd4aaa7bba21
  stem: gait_m0_80_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4432.735635300655
    torque: 4272.613343706711
    posture: 160.1222915939439
  solve_time_s: 9.470117664997815
  iterations: 13
  sha256:
    gait_m0_80_vy_p0_20_h_m0_10.yaml: b92fd8c91e04b79021b2bb1589553420ae77f598d75fc73433ef2df02411d39b
    gait_m0_80_vy_p0_20_h_m0_10.npz: e224badcc7a2d135d6e111c93a9b1b340a014314f2b0e9dcdc8bb1d687f58609
    gait_m0_80_vy_p0_20_h_m0_10_fit.npz: 861be5fcc276b1ec56faee313168b0ea1aac24e4ba991b8c88588a61b184d7f0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -0.6
  problem_key: 883f515346c94c8e
  stem: gait_m0_60_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4344.742996662671
    torque: 4189.941370805702
    posture: 154.80162585696897
  solve_time_s: 7.747965153001132
  iterations: 14
  sha256:
    gait_m0_60_vy_p0_20_h_m0_10.yaml: a196fa444e0286f6532b88e969acc8abf229491e114b3f9f69d6724396bec7d1
    gait_m0_60_vy_p0_20_h_m0_10.npz: 8915e4248e9e17edb9b944efbe748d20c1b68b7854186ca3a2ea7bf2f01b7c6e
    gait_m0_60_vy_p0_20_h_m0_10_fit.npz: 91637067d03329aed3c1e530bc0e3febf23ba8aaa1fd595ba7fbfa11fdfa3ea6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -0.4
  problem_key: a7227c1e213719b5
  stem: gait_m0_40_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4326.651600723245
    torque: 4223.797328744355
    posture: 102.85427197889044
  solve_time_s: 7.546869696001522
  iterations: 15
  sha256:
    gait_m0_40_vy_p0_20_h_m0_10.yaml: 828de206ee4289a5076b40c29273732621436ba7f3d0a390572dd7bf8bee86be
    gait_m0_40_vy_p0_20_h_m0_10.npz: 54952a34a15bb82348be33dabc24fd580836dc90ba05f08f1e2ad576194efa4a
    gait_m0_40_vy_p0_20_h_m0_10_fit.npz: 3242b1219c8842077ecda5e7f8006a24dce698074586ba72e374f7adb001ef5a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: -0.2
  problem_key: 2ac56abb62ec429e
  stem: gait_m0_20_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4400.512618976428
    torque: 4315.879451340784
    posture: 84.6331676356442
  solve_time_s: 7.8547896960008075
  iterations: 10
  sha256:
    gait_m0_20_vy_p0_20_h_m0_10.yaml: a736b2b2dfdd7232bfd9e37edfda70c79bfe0160bf30e546a98b9e456b419608
    gait_m0_20_vy_p0_20_h_m0_10.npz: f288d97ccb525539fa4c64d5d65913fc868b07e7f8f812e2767c0603b57e5588
    gait_m0_20_vy_p0_20_h_m0_10_fit.npz: e9ac102b2002ab38042dfbfa873e317b124e4ffe15bf58a9d344b65e910fef8e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.0
  problem_key: c5ab39999b21cfab
  stem: gait_p0_00_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4446.69135861591
    torque: 4361.3961679106305
    posture: 85.29519070527908
  solve_time_s: 6.426994239001942
  iterations: 9
  sha256:
    gait_p0_00_vy_p0_20_h_m0_10.yaml: e9c0e5b8aa144f100687fb8013d8469b25e6d25859dbd3bac7c1df8966533506
    gait_p0_00_vy_p0_20_h_m0_10.npz: e685904f3396313a757ad2ebcb99df68a1f4091463e00886ed6933ec7c0f53c5
    gait_p0_00_vy_p0_20_h_m0_10_fit.npz: 7a276fa4207e7222c86b7644055a2eeff3e40e833d64b57520288707d11f1dfc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.2
  problem_key: 0518a40c26da2108
  stem: gait_p0_20_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4456.384865869801
    torque: 4371.450986944872
    posture: 84.93387892492764
  solve_time_s: 4.3242317070034915
  iterations: 9
  sha256:
    gait_p0_20_vy_p0_20_h_m0_10.yaml: 7cc756c4e0d1ba4f60d90af0ae9c064a0c796cda9faf4f5bc7bb562e3379aa49
    gait_p0_20_vy_p0_20_h_m0_10.npz: 9881a769dfc7d5aee6fa120408e616818769e6031656c7a1f578050e43459183
    gait_p0_20_vy_p0_20_h_m0_10_fit.npz: 523a23a98b57e714233fbc6796b797d7432717e3b32689b16b3a53ee0e739feb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.4
  problem_key: da6ad2ddb352633a
  stem: gait_p0_40_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4437.67660447883
    torque: 4335.768405637276
    posture: 101.90819884155445
  solve_time_s: 2.3877731510001468
  iterations: 11
  sha256:
    gait_p0_40_vy_p0_20_h_m0_10.yaml: f1c3aeffa47bc49c6c94af66e055138e7b61b5b21a20a3c6dd08f49984d77cf4
    gait_p0_40_vy_p0_20_h_m0_10.npz: e3904521208b74b2656fb0dc89d2c81fb487f284d6b6e640ce5d5dc7de90da42
    gait_p0_40_vy_p0_20_h_m0_10_fit.npz: 978c24b1d68e0321e4c7f537c25bf5607b2173ccd064a1b1fdf969b28dbb7f9d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.6
  problem_key: 14bde9008ccf5df5
  stem: gait_p0_60_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4509.239310337025
    torque: 4359.786240208205
    posture: 149.45307012882122
  solve_time_s: 10.991335619000893
  iterations: 13
  sha256:
    gait_p0_60_vy_p0_20_h_m0_10.yaml: 3f69e41e176c32c7901a1f7fef09541b20474a7266bc30002a6ca17b91f9a596
    gait_p0_60_vy_p0_20_h_m0_10.npz: f8694636d5110c3958d18de6510a926da52e1b0f852146d806984e54b1f06ed8
    gait_p0_60_vy_p0_20_h_m0_10_fit.npz: 6415eef2959a58191980333d96a25b6798bc6662ac4a1d33362fc6c87e3e04bd
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.8
  problem_key: b539b0c905ecd0e4
  stem: gait_p0_80_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4644.880406650069
    torque: 4491.201770550413
    posture: 153.6786360996552
  solve_time_s: 8.505426980002085
  iterations: 10
  sha256:
    gait_p0_80_vy_p0_20_h_m0_10.yaml: 8bf918b8b9e0c49a94ced42c6ebc6ae7798cb184f61268526ff21f845b6cdea4
    gait_p0_80_vy_p0_20_h_m0_10.npz: a35b1bfb57049c3a55c5e9b2baa1d5cb7e4d4cb142d18140f43246f7f90e06d9
    gait_p0_80_vy_p0_20_h_m0_10_fit.npz: 7931c791926e3a613507883f9fad95bcf5926d45e57ac07277e6a7caad9753fe
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 1.0
  problem_key: 29f3ff9fa65cc122
  stem: gait_p1_00_vy_p0_20_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.10 m/s, h -0.10 m
  cost:
    total: 4812.327737948174
    torque: 4656.433625079842
    posture: 155.89411286833106
  solve_time_s: 3.130106338998303
  iterations: 11
  sha256:
    gait_p1_00_vy_p0_20_h_m0_10.yaml: ed2e695e24bd9219c3ecefb5618d3f0748797dba9480f0e1e3aacf79b0452277
    gait_p1_00_vy_p0_20_h_m0_10.npz: b93cf7d02ecb22b697bcad9c22b2bd20c27b240b57a342f0d209a1c0b34bc6a4
    gait_p1_00_vy_p0_20_h_m0_10_fit.npz: 84e1cf7123734b20872c5a962ef2d9f81ff890cf24783e645ea73106e4176ae4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.2
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: -1.0
  problem_key: 3e812737cd6cd693
  stem: gait_m1_00_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4308.416808743104
    torque: 4153.247515013633
    posture: 155.16929372947118
  solve_time_s: 12.66398886800016
  iterations: 41
  sha256:
    gait_m1_00_vy_p0_20_h_m0_05.yaml: 6f2c60e1ea694370ffc783dea5bbe7ba17b2a878563e5415020b410dc13461eb
    gait_m1_00_vy_p0_20_h_m0_05.npz: 37f665d7bc0fd3d7093766a7cab9ecbc1b523d4e080d56966e6d78776d4ea7eb
    gait_m1_00_vy_p0_20_h_m0_05_fit.npz: 92627c1f4a9c6bc36f849f0ffaccfdd741f065140557dae29641c793c669d917
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 0d70bb0aa93eb04e
  stem: gait_m0_80_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4164.891100562718
    torque: 4012.640590735483
    posture: 152.25050982723462
  solve_time_s: 10.252240320005512
  iterations: 12
  sha256:
    gait_m0_80_vy_p0_20_h_m0_05.yaml: deb22920f553f1550f3e85a0895a0b9d9f2078a03091957918e3de32cdb7608c
    gait_m0_80_vy_p0_20_h_m0_05.npz: b9d7a4a5c702b63efe720fecfca76c5c6f7c33ddfea5413dd84d6e9f4fdd7bbe
    gait_m0_80_vy_p0_20_h_m0_05_fit.npz: 07bb1f704690e94918f8e2342e31d291a73a2bd7e28f5132f74acd7f8399bfc7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: -0.6
  problem_key: a19f67103dfefbb4
  stem: gait_m0_60_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4070.7836733885615
    torque: 3923.29832307189
    posture: 147.4853503166712
  solve_time_s: 8.935853465998662
  iterations: 14
  sha256:
    gait_m0_60_vy_p0_20_h_m0_05.yaml: 5852044e1cab648cc51a7b66d2335e1bbd59d4385cc7a452f12fa1a3fb397559
    gait_m0_60_vy_p0_20_h_m0_05.npz: f1b592ec7c62fdd7acd44a9e4ddd3c9b2203d1dcc73a9842159f97b33ea904a0
    gait_m0_60_vy_p0_20_h_m0_05_fit.npz: 00134c88a0493aac807f26933928682693041f74934bbdca67ccdbb6435c5662
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: -0.4
  problem_key: 65a9f582fae5a1f2
  stem: gait_m0_40_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4047.2950047984614
    torque: 3949.667402390531
    posture: 97.62760240793045
  solve_time_s: 7.862452850000409
  iterations: 14
  sha256:
    gait_m0_40_vy_p0_20_h_m0_05.yaml: 6a18763133c3afd4bc3d4e2e37c79d3d0b2e25584fe77af1834914fc76623a39
    gait_m0_40_vy_p0_20_h_m0_05.npz: fe7001cac3dfc92fa62d3913aef0a217ed28e7819db8a2d8168af7ea5db8798e
    gait_m0_40_vy_p0_20_h_m0_05_fit.npz: 81e6bf6616f26e893e1f101905ac099b4843f9cf8268b30469534f25b0939a96
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: -0.2
  problem_key: ea1c07f31ee126f4
  stem: gait_m0_20_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4114.685984933648
    torque: 4034.403943213582
    posture: 80.28204172006555
  solve_time_s: 8.192081503999361
  iterations: 9
  sha256:
    gait_m0_20_vy_p0_20_h_m0_05.yaml: 6243b13eb8bbd96344cf06ee672a6fcce59eafb967c209e4cc65ed78077b1711
    gait_m0_20_vy_p0_20_h_m0_05.npz: a2d269f5fe6cb7a11b067d0f7eeb921160b84ebf692b84e787cce10c22b0e432
    gait_m0_20_vy_p0_20_h_m0_05_fit.npz: b8671fb508332c958e10062dc142b8b0317e730f748c7f6c5f7f98941ef0218a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.0
  problem_key: a20368ddf64fd554
  stem: gait_p0_00_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4155.542731893915
    torque: 4074.172149581642
    posture: 81.37058231227257
  solve_time_s: 4.5887171369977295
  iterations: 8
  sha256:
    gait_p0_00_vy_p0_20_h_m0_05.yaml: 44e3ee6b13a880d6f27fae7e9c4746ab200357f9124256582245227915f79401
    gait_p0_00_vy_p0_20_h_m0_05.npz: a64e5ee409f27abf766b308fee1246877e3416853e55c86cebbd8e1993ab13ba
    gait_p0_00_vy_p0_20_h_m0_05_fit.npz: 75e54f95b8ba8d30fc012283dba9873229f715f75ee79f550fb2e2e33b3a73bf
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.2
  problem_key: 41e13ee99937562c
  stem: gait_p0_20_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4161.366007109206
    torque: 4079.7007975518836
    posture: 81.6652095573228
  solve_time_s: 2.4131982710023294
  iterations: 8
  sha256:
    gait_p0_20_vy_p0_20_h_m0_05.yaml: ce2dbd28acdcd2a338dc82a3b212f0bb96d167c30ba0c72a068b5a182f342685
    gait_p0_20_vy_p0_20_h_m0_05.npz: cbf3bd67db0fe31cdb7f0a3c811c7c72cc74c43594f0eb9bb877e3c1e8d4d313
    gait_p0_20_vy_p0_20_h_m0_05_fit.npz: a18a34f286e7f93ba6d199bb17a20023ad414b9a6f13064b4048369be04db2fc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.4
  problem_key: b2ad3e6668b22e3c
  stem: gait_p0_40_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4139.3275694852455
    torque: 4040.1363764593116
    posture: 99.19119302593333
  solve_time_s: 3.831499297004484
  iterations: 11
  sha256:
    gait_p0_40_vy_p0_20_h_m0_05.yaml: 6a06800d1b96cb9ec1d6c09ebbfd664d77d6f636bdf556a40c91a31a7cb24c2a
    gait_p0_40_vy_p0_20_h_m0_05.npz: 94690c9bb705af2bbcccff1a1fbf76b1b011ad518cbe7fe22cefc093a5905796
    gait_p0_40_vy_p0_20_h_m0_05_fit.npz: 1260fdc83d6ba849f099e6a07697489bd74c815d15c6666fc0acf246d276d39c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.6
  problem_key: ee1080be718186c9
  stem: gait_p0_60_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4206.913578592439
    torque: 4059.9168349647302
    posture: 146.99674362770884
  solve_time_s: 5.462989747997199
  iterations: 12
  sha256:
    gait_p0_60_vy_p0_20_h_m0_05.yaml: 93c25a2f67796a7a63fbcac1834b6b1486367ff8508b0838a6e073462a16ee59
    gait_p0_60_vy_p0_20_h_m0_05.npz: eed0bf60b925ea6cc487f0860e64d55281e1229e438c6c31071fa409f7fa49ba
    gait_p0_60_vy_p0_20_h_m0_05_fit.npz: 71c04817e1265803f023be0427aa094de025c74ba2a463c6cb2ec7e1846f6aae
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.8
  problem_key: b8adec9f6303e9f1
  stem: gait_p0_80_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4340.16556661932
    torque: 4188.300667187907
    posture: 151.86489943141453
  solve_time_s: 8.694606311997632
  iterations: 12
  sha256:
    gait_p0_80_vy_p0_20_h_m0_05.yaml: c8b64f78a7b3caa6ae9411bcd27126914286eb7cbdfd01e40f856c712d7065be
    gait_p0_80_vy_p0_20_h_m0_05.npz: f44fbe1cfd701b5cbaf7c1acbdac2cb929d63d38e08d4cb58cfb14381ad09f1f
    gait_p0_80_vy_p0_20_h_m0_05_fit.npz: 94727c772a2a092a3b8ed805b5732b82d5c4f60e502fb931264f0caf145038df
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 1.0
  problem_key: e0a7b6812561c0af
  stem: gait_p1_00_vy_p0_20_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.10 m/s, h -0.05 m
  cost:
    total: 4506.360487063052
    torque: 4351.745459373833
    posture: 154.6150276892186
  solve_time_s: 3.920659164999961
  iterations: 11
  sha256:
    gait_p1_00_vy_p0_20_h_m0_05.yaml: f748fdb7e4215bdb948d18c4fbb6f7da05b05d9ddc09accbf154597aef091149
    gait_p1_00_vy_p0_20_h_m0_05.npz: 27b4ea61a8062ad22b1c39b714a17b4f1a94a6b4efa002adde7678a488a80bc2
    gait_p1_00_vy_p0_20_h_m0_05_fit.npz: ef86a16af31ab613e208c521ff7d9aded5aafc3918489d313513e0b1019cec8a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.2
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: -1.0
  problem_key: c7a58d8b3c76baeb
  stem: gait_m1_00_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.10 m/s
  cost:
    total: 4074.2836324924256
    torque: 3926.1282859156563
    posture: 148.1553465767688
  solve_time_s: 20.175673594996624
  iterations: 47
  sha256:
    gait_m1_00_vy_p0_20.yaml: dda4dfc7d3b9544d545edb045b32ec0631943c3b06dcca1de348b0b9ad355710
    gait_m1_00_vy_p0_20.npz: 5494d803409c74815454aafcb70e891d9c4f1b3821dbbc839757f5fde2420232
    gait_m1_00_vy_p0_20_fit.npz: 41f41ded6ccc7ebac372697de583e7318895d606093dbb0422ba69815f485f50
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:29669
- speed_mps: -0.8
  problem_key: fcf41451d2fd55ec
  stem: gait_m0_80_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.10 m/s
  cost:
    total: 3913.649347317155
    torque: 3766.3058459376416
    posture: 147.34350137951392
  solve_time_s: 30.756147059000796
  iterations: 48
  sha256:
    gait_m0_80_vy_p0_20.yaml: 902202359f727f405c6917ad7bb081021da027757ec00f7d33629589c34700b1
    gait_m0_80_vy_p0_20.npz: daa83f0f12bd75800c486a0598c43996f510ff8a04a618e204638282eb5781dd
    gait_m0_80_vy_p0_20_fit.npz: 0962ad69019f0dd3c378eb98eda861abac92b005c63ae039f7a8f105b61eba94
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:29669
- speed_mps: -0.6
  problem_key: 9b2c445fbbecd72d
  stem: gait_m0_60_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.10 m/s
  cost:
    total: 3800.5913387530863
    torque: 3657.8061910627252
    posture: 142.7851476903611
  solve_time_s: 17.95732776600198
  iterations: 18
  sha256:
    gait_m0_60_vy_p0_20.yaml: 43df1442554b2d0887633afe73a6b32120f4d1f55eed6cb82864e64517dad56f
    gait_m0_60_vy_p0_20.npz: 21341bdf49dc9f1d8997f381fff1b9b9bdc95029c585ce2e701a8568b9e7cf48
    gait_m0_60_vy_p0_20_fit.npz: d733131f03846b741cf3f48aecca83875504bce26911d4787f6437980357d5af
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: -0.5
  problem_key: 2ec9658238bc5bd6
  stem: gait_m0_50_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of -0.50 m/s, vy -0.20 m/s (was warm from -0.50 m/s,
    vy -0.20 m/s)
  cost:
    total: 3764.193128562409
    torque: 3632.157256011552
    posture: 132.03587255085733
  solve_time_s: 4.503528022003593
  iterations: 18
  sha256:
    gait_m0_50_vy_p0_20.yaml: fe33d60d54004caa7821e2a1561ce6ef8935e31a2c648be16be9aba8b22c4160
    gait_m0_50_vy_p0_20.npz: 4da2231e27b3752c812026657c485da9cfd57dec08d7131c4d3539578d82f8c0
    gait_m0_50_vy_p0_20_fit.npz: bd7a124d662c18206ca068ef7a664779bebcb1495e8c1be09619a3a4af714eaf
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:10121
- speed_mps: -0.4
  problem_key: f477bc3b5a57917f
  stem: gait_m0_40_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of -0.40 m/s, vy -0.20 m/s (was warm from -0.40 m/s,
    vy +0.10 m/s)
  cost:
    total: 3765.025668426519
    torque: 3673.969949417484
    posture: 91.05571900903513
  solve_time_s: 11.293102242001623
  iterations: 14
  sha256:
    gait_m0_40_vy_p0_20.yaml: 6719c338197572ff7dafbdae29dd2f545fbb4f771b229c54eca948d066d2d6f2
    gait_m0_40_vy_p0_20.npz: 9200fab89d4f3a4b1fb4cfb755ccdd4566810f8c0c0269999d7643ec9a7d3eaa
    gait_m0_40_vy_p0_20_fit.npz: 636fe4532a9fffb03e5f99a882e7654d37c3dd3338523a9008b497e976ac9cc1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:9492
- speed_mps: -0.2
  problem_key: b396f97cb347e1d2
  stem: gait_m0_20_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.10 m/s
  cost:
    total: 3825.1821531987907
    torque: 3753.4013508325347
    posture: 71.78080236625615
  solve_time_s: 10.517572976998053
  iterations: 12
  sha256:
    gait_m0_20_vy_p0_20.yaml: 1044e9d0cbd145d13a8b4f0ee260c93b8151e411647ed40b576eea5eb7243865
    gait_m0_20_vy_p0_20.npz: 0702b4d49522d0ffbde40cb15fdc9d28bcbd21c1f18e5ba710797adc471de29b
    gait_m0_20_vy_p0_20_fit.npz: d5526eb1c84c4bd4160b14e5d8ce706ab8faf3548c2bb6b495cc43deb8b94672
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.0
  problem_key: 25359a0cfe589569
  stem: gait_p0_00_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.10 m/s
  cost:
    total: 3859.857479747511
    torque: 3787.7572038660032
    posture: 72.10027588150786
  solve_time_s: 11.104173157000332
  iterations: 11
  sha256:
    gait_p0_00_vy_p0_20.yaml: 0a6a4640c35c36513cac203466909c0f0c317fb521732dc81d55a33fc3b7fedc
    gait_p0_00_vy_p0_20.npz: d8df3c6c1643d3747ef8a270640db65a1bc0a3b93d4a1e96dec0368590a7e59b
    gait_p0_00_vy_p0_20_fit.npz: dc1595a7dc4481c66492218cf9b8a879314723c40e26f928a61260dba10a9b16
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.2
  problem_key: 7126cc148ebfc72d
  stem: gait_p0_20_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.10 m/s
  cost:
    total: 3857.484532081795
    torque: 3785.0501895416537
    posture: 72.4343425401413
  solve_time_s: 2.5709254520043032
  iterations: 11
  sha256:
    gait_p0_20_vy_p0_20.yaml: 74eec1c2b423096e8fc88e39c67479e57eacb211f0f2c6b40c0c506044e9e6ae
    gait_p0_20_vy_p0_20.npz: 87d890a5ca97b9af622a6bce324b9f097a46ca075fe30b156be15ef5d5c58034
    gait_p0_20_vy_p0_20_fit.npz: b6a898923d7b013676afde94ac2bd155b8b83f065c658173a193fca295a1d271
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.4
  problem_key: 71dd7c1d9bd4148b
  stem: gait_p0_40_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.10 m/s
  cost:
    total: 3827.028396570091
    torque: 3737.223126054112
    posture: 89.80527051597915
  solve_time_s: 5.196817120006017
  iterations: 11
  sha256:
    gait_p0_40_vy_p0_20.yaml: 463d88b3ba05134d330d3e9d1f17a600ba87050457f7d838239148f5c36ae977
    gait_p0_40_vy_p0_20.npz: 34bfae1cd4f6e3cf6efeb37912d9eb17a6f54002dda049949edaf4930d2b73b9
    gait_p0_40_vy_p0_20_fit.npz: 769050b6e384272fb41c699190ad908d772c4f5273e5654c4f899b0f2727467f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.5
  problem_key: 17ba0a59ea175d2e
  stem: gait_p0_50_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.20 m/s
  cost:
    total: 3841.328525923629
    torque: 3709.729532762375
    posture: 131.59899316125393
  solve_time_s: 8.029654475001735
  iterations: 26
  sha256:
    gait_p0_50_vy_p0_20.yaml: 285c1d475f6f128a1b46cafa1b7bbe227b5182663e3503fa41f086b1a2dfb586
    gait_p0_50_vy_p0_20.npz: fa2fe57e3836dec29d977430002c8158f13665e77404e4b300d695a4d0f33400
    gait_p0_50_vy_p0_20_fit.npz: 72ae94360e3145a737b195152fd5e8d54099dc543f8b65bceff3d2172ee0a60b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:10013
- speed_mps: 0.6
  problem_key: db63570a78e04d6b
  stem: gait_p0_60_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.10 m/s
  cost:
    total: 3894.7487707897317
    torque: 3754.2367948117108
    posture: 140.51197597802144
  solve_time_s: 11.21669241899508
  iterations: 13
  sha256:
    gait_p0_60_vy_p0_20.yaml: 5aa8cbf2e8b1b277243681afae274782d616ec8e9c54db0c1fc9b02fc629a9f0
    gait_p0_60_vy_p0_20.npz: be13a9bbc88346728250d3a5a9ef3584177fa1c86f20d66099c73dfc22b045e9
    gait_p0_60_vy_p0_20_fit.npz: dcac0c09f5c942f625c8950fd91b9c23d37602a05ff6f15fc75351a7828dd8f2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.8
  problem_key: da8102de7eb50474
  stem: gait_p0_80_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.10 m/s
  cost:
    total: 4040.8746074336027
    torque: 3894.131678574479
    posture: 146.7429288591238
  solve_time_s: 8.520583208999597
  iterations: 11
  sha256:
    gait_p0_80_vy_p0_20.yaml: 6a1ee6d19090370e5e3b20de03848094a0851501b878dfa3ce3a97b5a0e7caac
    gait_p0_80_vy_p0_20.npz: 1821cdd5a766669d54120e2ef0fa54a330c3832bd67293806148caee63d15713
    gait_p0_80_vy_p0_20_fit.npz: 9e79d93ccc3ccf42e724518e5d43612641fbbb280afeb91c349cee463f8ae492
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 1.0
  problem_key: 3008f9bc885c5ee1
  stem: gait_p1_00_vy_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.10 m/s
  cost:
    total: 4228.54698181182
    torque: 4076.828164825718
    posture: 151.7188169861011
  solve_time_s: 11.906304535004892
  iterations: 11
  sha256:
    gait_p1_00_vy_p0_20.yaml: 69074ebfcdb0a4357c28227f36256be22bbc052ec4630ff27d42e588cd475534
    gait_p1_00_vy_p0_20.npz: 96e2712ff1ff5fe33e1fd521acd0ac49aed32552a2d3bed467e5b3592b34f2c8
    gait_p1_00_vy_p0_20_fit.npz: caaaf67ad19d769e8223a39d5abcce39af3e3eb788d58dcd7853c92c2d19215a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.2
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: -1.0
  problem_key: 4c07ba134d3fe6ee
  stem: gait_m1_00_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4516.844364565228
    torque: 4368.499790902131
    posture: 148.34457366309687
  solve_time_s: 10.312727490003454
  iterations: 15
  sha256:
    gait_m1_00_vy_p0_20_h_p0_05.yaml: 6e3b88c2b72aa780fc4d2cea8f25d9dd2418bb71c31ae215a650285eb7dbce82
    gait_m1_00_vy_p0_20_h_p0_05.npz: 0247e2009b560ef6fc2a19f7cb175e91d9eff448934b791e2f824d0337eb6403
    gait_m1_00_vy_p0_20_h_p0_05_fit.npz: 0179b44eb5e57e7ab3a6f8cf746462e7c1786807d3b1d6d16704b85078116a3f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 65035f9df7de58f5
  stem: gait_m0_80_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4361.425578776258
    torque: 4213.631245656567
    posture: 147.79433311969058
  solve_time_s: 26.633506906997354
  iterations: 31
  sha256:
    gait_m0_80_vy_p0_20_h_p0_05.yaml: 8b8c31490a31c1efe3be3a9a97d684110e52dffdf159e267a4f462c7858af0f1
    gait_m0_80_vy_p0_20_h_p0_05.npz: 5510268ea7592474c76b983fa8fcc62a16fd3e81059a79f3dbb868b828e5b52f
    gait_m0_80_vy_p0_20_h_p0_05_fit.npz: 587caebb08e0717d2ef341226e162095938aa457644911fb80d8f4ca897e6eb5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:29669
- speed_mps: -0.6
  problem_key: 65742068701cc472
  stem: gait_m0_60_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4252.290452765915
    torque: 4108.6483375863645
    posture: 143.64211517955016
  solve_time_s: 7.102588606998324
  iterations: 14
  sha256:
    gait_m0_60_vy_p0_20_h_p0_05.yaml: 52329993fb1f22adc7ba153358508b57e2a726c9373e0ff8f6c932a552701498
    gait_m0_60_vy_p0_20_h_p0_05.npz: 529df06d43151f1a7b0fcb0a224814f2565a5ca51e256afc273156918e4fbbfd
    gait_m0_60_vy_p0_20_h_p0_05_fit.npz: 4fb9289ff3a701ea8cb0855067a94a12e5619330cb48604dc9663bfd986e6806
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: -0.4
  problem_key: 33628819cd6a76a8
  stem: gait_m0_40_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4209.688293476258
    torque: 4111.043669621323
    posture: 98.6446238549349
  solve_time_s: 16.21374517199729
  iterations: 21
  sha256:
    gait_m0_40_vy_p0_20_h_p0_05.yaml: bbba7da5b9c0c8712d46f4ad06729b75fa7941876c1b5ce72137e46a87770ba4
    gait_m0_40_vy_p0_20_h_p0_05.npz: 598ee70234c15b7ef29b4a78b314ad47df5db17f5bfcab179849823cbb427c11
    gait_m0_40_vy_p0_20_h_p0_05_fit.npz: 8b1baf1c74302ade0be3489193f923c29781957d1d1b959f8ac2d587a0fe4c1d
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: -0.2
  problem_key: 2f8150dbe02c206c
  stem: gait_m0_20_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4259.372905596035
    torque: 4178.813146394299
    posture: 80.55975920173631
  solve_time_s: 9.331220918997133
  iterations: 11
  sha256:
    gait_m0_20_vy_p0_20_h_p0_05.yaml: fe87fc5397b3080ed5261bbfa515da3bffd3535ff08db632b17f81b5d04663fe
    gait_m0_20_vy_p0_20_h_p0_05.npz: 677c0cbce06cec0014dd0ca894c5d6348285128fda5aa6d99a2994159e59b3e9
    gait_m0_20_vy_p0_20_h_p0_05_fit.npz: 407d050c3e6648383b535161f1187474572907c06b965fe8cd29d5f69ab3ed2b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.0
  problem_key: 9b1062fe915d1f8b
  stem: gait_p0_00_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4289.388255659812
    torque: 4208.568830607044
    posture: 80.81942505276712
  solve_time_s: 4.488624825004081
  iterations: 8
  sha256:
    gait_p0_00_vy_p0_20_h_p0_05.yaml: a91f742e05ee5da4a7b03b6b05a97f0acc15d47e86ea0b7267960419defbbb37
    gait_p0_00_vy_p0_20_h_p0_05.npz: 002ec733532ef8471094a2f8ab135aaa8109478b1ab5c4d3d3f1aec4702b47a0
    gait_p0_00_vy_p0_20_h_p0_05_fit.npz: e829ddd92febe4ef8db045e75ac4dbfc6d35097e6c3684d25764c4f534a4e051
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.2
  problem_key: 0dbdc6628b421490
  stem: gait_p0_20_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4289.170357570434
    torque: 4208.270575954412
    posture: 80.89978161602244
  solve_time_s: 3.7543167080002604
  iterations: 8
  sha256:
    gait_p0_20_vy_p0_20_h_p0_05.yaml: a01afd43663aa339aa9bb964bfc3977438c1734a0b92963f19e942a578a04ffd
    gait_p0_20_vy_p0_20_h_p0_05.npz: 3923421df15b6fc1d01dda32af440f3a392ea80fa97e3c0c581207419507912a
    gait_p0_20_vy_p0_20_h_p0_05_fit.npz: 4959671aefc7c95ca4c7b2556b437b1c5bf9de63385b0192aa478482748caa88
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.4
  problem_key: 0ab351ab99f3c70f
  stem: gait_p0_40_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4267.165024697257
    torque: 4168.065984568579
    posture: 99.09904012867892
  solve_time_s: 5.191982199998165
  iterations: 10
  sha256:
    gait_p0_40_vy_p0_20_h_p0_05.yaml: c3ebcb901c487b534e0403d53d944e92ad2e18d4ba238dd43b17f9eb8525d23b
    gait_p0_40_vy_p0_20_h_p0_05.npz: d908039a746e3d0025489799ea97dfc6a8e069554973daa4ab691ace6c5b456c
    gait_p0_40_vy_p0_20_h_p0_05_fit.npz: fc74875b349563e7b3eb817dd9ffb6600ded734b83b30d22185bc074ae07ced1
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.6
  problem_key: a4c571b6564a5557
  stem: gait_p0_60_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4339.5504492167765
    torque: 4192.945528883785
    posture: 146.60492033299187
  solve_time_s: 3.221067578997463
  iterations: 12
  sha256:
    gait_p0_60_vy_p0_20_h_p0_05.yaml: 5999d9cfefb63bddee73c8a653f7c4d6bb83573873c112b133607682c616cdd5
    gait_p0_60_vy_p0_20_h_p0_05.npz: 7be2e9e0389c08a4bbe8d282cc267b5eafc232e1dcb551b0dea1daf81d2bd04e
    gait_p0_60_vy_p0_20_h_p0_05_fit.npz: ed6b7430c689823f5bcc5cd4d3957358464b2018d94f40334f40080650b4d1ef
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.8
  problem_key: c4c73bf7c7e6638b
  stem: gait_p0_80_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4479.681841431275
    torque: 4325.473980526178
    posture: 154.2078609050956
  solve_time_s: 9.23454635500093
  iterations: 12
  sha256:
    gait_p0_80_vy_p0_20_h_p0_05.yaml: 475a2ec4e29748e67d65dd4ab33ad3dde86b6b4359cab81d6a86b20cdd723fdd
    gait_p0_80_vy_p0_20_h_p0_05.npz: 5fbd4e3be92735e0ad03bd7e480f4b283732fe14e1ef07e71065729f089780ba
    gait_p0_80_vy_p0_20_h_p0_05_fit.npz: 6f538793b3ccaf6d3101ce2c26403bade5250f97032ca6e01688ae89f35bd1e0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 1.0
  problem_key: 56f1c88c163321e0
  stem: gait_p1_00_vy_p0_20_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.10 m/s, h +0.05 m
  cost:
    total: 4661.241077309569
    torque: 4501.333938353454
    posture: 159.90713895611498
  solve_time_s: 6.2441251869968255
  iterations: 12
  sha256:
    gait_p1_00_vy_p0_20_h_p0_05.yaml: 5b7fae81902044f4c298ad7b35e2658cd6110bc4965f81afec688d5d41669ee6
    gait_p1_00_vy_p0_20_h_p0_05.npz: c3b67ab0890a8a8d4f71805cbb3a89612440387294386e552a7c08ebe74a9577
    gait_p1_00_vy_p0_20_h_p0_05_fit.npz: 33243e15644b1e71f6888691d98fe6a1508999547cac04b01889b1e05a198b48
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.2
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: -1.0
  problem_key: 5f5a83b1fbaf223b
  stem: gait_m1_00_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4940.706993891298
    torque: 4792.3974016191205
    posture: 148.30959227217826
  solve_time_s: 13.633553225001378
  iterations: 17
  sha256:
    gait_m1_00_vy_p0_20_h_p0_10.yaml: 839a7e9851fc80ef82f5ce0b5827e33d107e23f9a9f2965b04e2be063dbafb6a
    gait_m1_00_vy_p0_20_h_p0_10.npz: a36320317a41a45b05731e19757cba7031011db6fc4e04f064bbf6503df26a28
    gait_m1_00_vy_p0_20_h_p0_10_fit.npz: 949dc6b815d9d69965c91353e0cf80af8130e395325b25b9d1455853552368ae
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 5c2638056eec8fc4
  stem: gait_m0_80_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4788.637752831388
    torque: 4640.557025450742
    posture: 148.08072738064638
  solve_time_s: 26.007324547994358
  iterations: 45
  sha256:
    gait_m0_80_vy_p0_20_h_p0_10.yaml: 6098857a9998724b2712ab336fbbb1cae3d297a22c680cab9b56668adf80ff61
    gait_m0_80_vy_p0_20_h_p0_10.npz: 5470a1e04dba03a35f09705d8b182dd4e1e2e54336d10baffa13b810f3de4a69
    gait_m0_80_vy_p0_20_h_p0_10_fit.npz: da596e3543e3e7a2a1617b8f36802bd1ceb5ff8716594045f542393993a07ce4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:29669
- speed_mps: -0.6
  problem_key: 819c4873df44fc0b
  stem: gait_m0_60_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of -0.60 m/s, vy -0.20 m/s, h +0.10 m (was warm from
    -0.60 m/s, vy +0.10 m/s, h +0.10 m)
  cost:
    total: 4682.485004467768
    torque: 4538.664236216835
    posture: 143.8207682509334
  solve_time_s: 3.522247804001381
  iterations: 1
  sha256:
    gait_m0_60_vy_p0_20_h_p0_10.yaml: 7338fee6c7f319cb20ed9c35ac351d7ced256bf33399c36f21c70a91220104e5
    gait_m0_60_vy_p0_20_h_p0_10.npz: 91ac50f631497e5bd4525ee07b5a7fe0e77449a8a39dd451cebc91c2c8091ef5
    gait_m0_60_vy_p0_20_h_p0_10_fit.npz: b6213a08928271733fa66f89d9e3cf3d907ac1011fe552ede3b217865d576166
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:9489
- speed_mps: -0.4
  problem_key: 6bdcec3822d08057
  stem: gait_m0_40_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4640.128739087047
    torque: 4537.50557579361
    posture: 102.623163293436
  solve_time_s: 30.12170631099434
  iterations: 36
  sha256:
    gait_m0_40_vy_p0_20_h_p0_10.yaml: 0593afdf10f3f5afac6ebd6602b1ad918328a2102dd789a00b191d90713e1900
    gait_m0_40_vy_p0_20_h_p0_10.npz: b7c638b2c2fa63f670feec47c401daad3564b45c9a5846a4feb457358888d31a
    gait_m0_40_vy_p0_20_h_p0_10_fit.npz: 0d2ef2e61c5b4d57ee1090741f3784ff39ccbeed58bae67cabc4913c50338efe
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: -0.2
  problem_key: 5ad2c0501a8c6a83
  stem: gait_m0_20_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4686.823544115881
    torque: 4602.130726117473
    posture: 84.69281799840772
  solve_time_s: 4.719436826002493
  iterations: 9
  sha256:
    gait_m0_20_vy_p0_20_h_p0_10.yaml: f2ea79c8e88781ba729bded6e5e27fab71d98fc38a3815292eb64e9c42bb9e8e
    gait_m0_20_vy_p0_20_h_p0_10.npz: d4a59bd6835555f217591adcb3d813c9e802549a8f9d21c82e4b0140c2af889f
    gait_m0_20_vy_p0_20_h_p0_10_fit.npz: 6a43b4061e4fe7cda8dd039e5178ba415ae5db2ab5b3213eabe3939de6b92302
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.0
  problem_key: a0f58ff328626ea5
  stem: gait_p0_00_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4717.622816511582
    torque: 4632.238058372395
    posture: 85.38475813918633
  solve_time_s: 2.6169258849986363
  iterations: 9
  sha256:
    gait_p0_00_vy_p0_20_h_p0_10.yaml: 61f60090e6b1104358aaac925d258b6f885dfc75210dcd6664779c9bd1c6ea82
    gait_p0_00_vy_p0_20_h_p0_10.npz: 704f42e5f39d9f205cff92aac47bdc70310a5fdbf578080d97fa0c745552ad51
    gait_p0_00_vy_p0_20_h_p0_10_fit.npz: 95d395ba35e5276fb91463f2c6b13b08607a263e3e51e358d128ea1fe82f34a0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.2
  problem_key: 1b0e79bbda930bb8
  stem: gait_p0_20_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4718.190540699911
    torque: 4632.051700450529
    posture: 86.1388402493826
  solve_time_s: 5.302360925001267
  iterations: 7
  sha256:
    gait_p0_20_vy_p0_20_h_p0_10.yaml: c9ec71f0664784d8de9934fb6afbda3d8b0740d91f2c376877bd041f0fd5ac61
    gait_p0_20_vy_p0_20_h_p0_10.npz: 4844ced4e153518c92991fddf85d1787c87cd3fe1f218c6429a1395da1c256c1
    gait_p0_20_vy_p0_20_h_p0_10_fit.npz: 3acb4ea9f36ca4ae49cc0f2bec2a55ef1612ac57982c023feb6a13891e47ea03
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.4
  problem_key: a92e3e7d8403b517
  stem: gait_p0_40_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4698.857817240307
    torque: 4593.126935986218
    posture: 105.7308812540879
  solve_time_s: 10.25230728599854
  iterations: 11
  sha256:
    gait_p0_40_vy_p0_20_h_p0_10.yaml: 096d66fbe7a832b3976f1997eba6993c7495823490ff75e00d9feee2209b2226
    gait_p0_40_vy_p0_20_h_p0_10.npz: 1886f4f27073a05c08729bb347b0d3259a1bd2700c75da2233f16582f805e722
    gait_p0_40_vy_p0_20_h_p0_10_fit.npz: b9c96f8f781d960a9882d96318ec49cf3ce42e96956f8db660fbee49dcdb7c23
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.6
  problem_key: cd376604aed4be15
  stem: gait_p0_60_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4773.962261548675
    torque: 4624.439407823752
    posture: 149.52285372492335
  solve_time_s: 7.8994212269972195
  iterations: 10
  sha256:
    gait_p0_60_vy_p0_20_h_p0_10.yaml: 60712c1cb3bb313f2286065a927c87480128574f576c792cdff17fe3dd1e9527
    gait_p0_60_vy_p0_20_h_p0_10.npz: 4677993ed7faf050d3720ceb15d16a4987dece64e6e557c0eb16b3e635d24346
    gait_p0_60_vy_p0_20_h_p0_10_fit.npz: ba30b36fe2caa0a024e94138cc5c9a5306acf7b3b65dd1ae98f046ac84093a1e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.8
  problem_key: 4d4227cefba8806c
  stem: gait_p0_80_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 4912.156339680883
    torque: 4751.676121977169
    posture: 160.48021770371395
  solve_time_s: 10.335085149003135
  iterations: 13
  sha256:
    gait_p0_80_vy_p0_20_h_p0_10.yaml: b2cb3b47bf8315f0e3dce9b7243da950a435209829ee573975bfea5d35a850f3
    gait_p0_80_vy_p0_20_h_p0_10.npz: 2ee70f9cf9ba9ce97f6e2c0f7d6a215865ed1802afb161c572cc6986fb3db1d1
    gait_p0_80_vy_p0_20_h_p0_10_fit.npz: fc429580ba61e0f71f8dcbff6762fc1361e1e3a2aab3ff94bc2d48cd1e010c11
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 1.0
  problem_key: 349885b51b53ba03
  stem: gait_p1_00_vy_p0_20_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.10 m/s, h +0.10 m
  cost:
    total: 5091.57919837133
    torque: 4923.638241203313
    posture: 167.94095716801775
  solve_time_s: 12.459401915002672
  iterations: 13
  sha256:
    gait_p1_00_vy_p0_20_h_p0_10.yaml: 3fc590614134fb401f196c240cdf1a6639761d56e888554c1c9f1a49f0d5414d
    gait_p1_00_vy_p0_20_h_p0_10.npz: 247b555fbbc0a95d73ff04cd741238be9386439f7c21f459a4c854a46252139c
    gait_p1_00_vy_p0_20_h_p0_10_fit.npz: 971cadb2eef8d0a3d267d88555dc213b8e8901e5b179c7564bdabc54088d3aee
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.2
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: -1.0
  problem_key: 2806579ad94a96dc
  stem: gait_m1_00_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4620.485858868056
    torque: 4432.623243524195
    posture: 187.86261534386156
  solve_time_s: 9.790142081998056
  iterations: 18
  sha256:
    gait_m1_00_vy_p0_30_h_m0_10.yaml: e96f3165ec8645a0a90b6b888d0288c8605fdb15906fca3683d4c937a92e8f9d
    gait_m1_00_vy_p0_30_h_m0_10.npz: 46b7179a2b193cdf502b587a2ed192940c06608a673bafc97d1707cd597c2c02
    gait_m1_00_vy_p0_30_h_m0_10_fit.npz: 9e975f3c4b7af3d1a79347d98faef2cc69c0f765201a0c4dc12624953a400ec0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 8e27e283544377a5
  stem: gait_m0_80_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4483.531795413984
    torque: 4300.029623673323
    posture: 183.50217174066114
  solve_time_s: 22.91120667799987
  iterations: 39
  sha256:
    gait_m0_80_vy_p0_30_h_m0_10.yaml: 026c71168ec70882252f6a0bbd8a3a9e2756f38086c234c0446581daff59c6dc
    gait_m0_80_vy_p0_30_h_m0_10.npz: 034767f0bd3686955be4c3b3136c1ca3475e7804709738f5bce410fb2ac6c104
    gait_m0_80_vy_p0_30_h_m0_10_fit.npz: 8e7f6b7a6fb5b6e174b16245b0b0f4fbac078a3f3bcfbbe3e204aab29b1ad635
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -0.6
  problem_key: f77aedb3fa6d71e4
  stem: gait_m0_60_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4400.608392958028
    torque: 4228.787978210583
    posture: 171.82041474744508
  solve_time_s: 10.821619977999944
  iterations: 26
  sha256:
    gait_m0_60_vy_p0_30_h_m0_10.yaml: f38b7d444cda07c1b735741b9d350749e3a91c6dd5402581ff6891a30e00951e
    gait_m0_60_vy_p0_30_h_m0_10.npz: aea17fac639ea7e09a7c8ae93b3bea6401dfc58a81f8ce30500d9b9112108808
    gait_m0_60_vy_p0_30_h_m0_10_fit.npz: 29e57db0c681d144b3222eb8e8c412e0a6fc0cee6452c11f11637e50e9b3f5a4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:29669
- speed_mps: -0.5
  problem_key: 5413a240c9c3325c
  stem: gait_m0_50_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of -0.50 m/s, vy -0.30 m/s, h -0.10 m (was warm from
    -0.50 m/s, vy -0.30 m/s, h -0.10 m)
  cost:
    total: 4382.562445084799
    torque: 4226.043978291515
    posture: 156.51846679328497
  solve_time_s: 3.7194719160033856
  iterations: 12
  sha256:
    gait_m0_50_vy_p0_30_h_m0_10.yaml: 13d61384fa10b22ace613494a36fc13d1f98fa1f8171ae1636bc60d9aa79ef0f
    gait_m0_50_vy_p0_30_h_m0_10.npz: 5ec2a0fbb23fde38e6a6e96aaa5cded9781abe51a55f8f653ca80086d2fd6861
    gait_m0_50_vy_p0_30_h_m0_10_fit.npz: 0b0b67ca473ebc038a5fbaeeb727c2242baff3bafaa3be59ffa79a8a4d196e09
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:9949
- speed_mps: -0.4
  problem_key: 478c6540c6dd03ef
  stem: gait_m0_40_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4429.50786346775
    torque: 4316.9162641997955
    posture: 112.59159926795527
  solve_time_s: 6.929957938998996
  iterations: 16
  sha256:
    gait_m0_40_vy_p0_30_h_m0_10.yaml: 48cb3903ec04be644d5f8d27d8d12daef49c82713d8369c4d1b2e68d75591619
    gait_m0_40_vy_p0_30_h_m0_10.npz: b0eb8abb14cbd0ec3c57d9eefa8b69b9d4452671c079f3e82a076a618ed97dd6
    gait_m0_40_vy_p0_30_h_m0_10_fit.npz: f037225bbe38ce28040d1d748289d5a4945e5164d6f48376207bb6c8a69d6ac6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: -0.2
  problem_key: 9ebeb325cbba4a04
  stem: gait_m0_20_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4538.965524136591
    torque: 4423.744669929012
    posture: 115.22085420757885
  solve_time_s: 7.009992736995628
  iterations: 9
  sha256:
    gait_m0_20_vy_p0_30_h_m0_10.yaml: d25d9e6e0a8515ba5e63cefba1650d0c672c0b40655e7ab938a7881f0a91f9cc
    gait_m0_20_vy_p0_30_h_m0_10.npz: 0745011209d4fc79c2d5e1d6aa9a54767352e6a568e4eb52fe2903f107b69526
    gait_m0_20_vy_p0_30_h_m0_10_fit.npz: 01166f4d9abda783ab98a1a7a6ae2695ce1a267a5aeaa1bd3fe5b6e864848466
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.0
  problem_key: 596738b2d2c4f889
  stem: gait_p0_00_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4594.2387515388
    torque: 4472.837640267973
    posture: 121.40111127082645
  solve_time_s: 10.284138797993364
  iterations: 11
  sha256:
    gait_p0_00_vy_p0_30_h_m0_10.yaml: 5bb1c706d4417c1821e667b6db0f663bdcfe96cf64eb91f6e93b42775ac467ec
    gait_p0_00_vy_p0_30_h_m0_10.npz: 29d5f570abdb4e3e28d9f33d9ef9b641e53c76feff0eeec7f258f4ad3d637fc3
    gait_p0_00_vy_p0_30_h_m0_10_fit.npz: db2bea4de679c9b7ce4cf32deff91c694cedfd47f5fa28a326c45510994a6b33
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.2
  problem_key: c6ffac9d143f2c7a
  stem: gait_p0_20_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4594.290296960705
    torque: 4478.987257551498
    posture: 115.30303940920673
  solve_time_s: 7.513690220999706
  iterations: 14
  sha256:
    gait_p0_20_vy_p0_30_h_m0_10.yaml: d2caeb729a257b8080946dd50ff0f58ec8ab0f2b382ed8c607f8a438cdee7863
    gait_p0_20_vy_p0_30_h_m0_10.npz: 576a44a0059c8b3a2a625528616c2716bd5fb31c6ee6a08bd1d5e849a510b26a
    gait_p0_20_vy_p0_30_h_m0_10_fit.npz: 660465ff1fba63df229ef91da1c010e64b87f45b56f35382f4c7efe93688798e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.4
  problem_key: 6e74f8f034a739cf
  stem: gait_p0_40_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4539.402296054412
    torque: 4427.658775414146
    posture: 111.74352064026644
  solve_time_s: 15.084415448996879
  iterations: 18
  sha256:
    gait_p0_40_vy_p0_30_h_m0_10.yaml: cd09e1563a3da132365705bc0a14c7001bc9522e3ab6953ce8d7c68027321ee4
    gait_p0_40_vy_p0_30_h_m0_10.npz: 6d7e17757f029d0f8ddf3354cc6e55507fef220d2fc5f9aa8a493406bf1ddb2b
    gait_p0_40_vy_p0_30_h_m0_10_fit.npz: ca6ee38eeb1840753542681a0c5a9e2f22ac864c10337c4e7aea2415d63606d2
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.5
  problem_key: ec3e48f6c27cdb7a
  stem: gait_p0_50_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s, h -0.10 m; pair re-solved
  cost:
    total: 4516.449301428353
    torque: 4360.98610692522
    posture: 155.46319450313194
  solve_time_s: 3.148562596004922
  iterations: 12
  sha256:
    gait_p0_50_vy_p0_30_h_m0_10.yaml: f245a5171d6f7adcc33c0c0dd24db7b8dd03eaca7ebc931aab724584ff367287
    gait_p0_50_vy_p0_30_h_m0_10.npz: e4d22dd2442ab7efc9afb6f1b5a60d2a73cb12e013313bc9a6b09876ffa116da
    gait_p0_50_vy_p0_30_h_m0_10_fit.npz: 3a5947c8792988861300def4e3ff7870cefa1ab3dabdbe6a8419808c65935b10
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:9949
- speed_mps: 0.6
  problem_key: bd29a2e2a026880c
  stem: gait_p0_60_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4562.426726806067
    torque: 4392.524251881893
    posture: 169.90247492417382
  solve_time_s: 10.7987799659968
  iterations: 13
  sha256:
    gait_p0_60_vy_p0_30_h_m0_10.yaml: 6b83e08dc412a8170e703c4a2d23e4a9cf088b415a3545666d4a5df62a763fdc
    gait_p0_60_vy_p0_30_h_m0_10.npz: a9577009fa5083f07f3650b871ae573ae65da3f17b09e890c6e398bef3356f24
    gait_p0_60_vy_p0_30_h_m0_10_fit.npz: d9d9d2c21f12f7c775b56720b506136afb45b0b828bca1abb3d454385edfe885
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 0.8
  problem_key: 154924ebe3324cbb
  stem: gait_p0_80_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4693.274160526858
    torque: 4516.592567726287
    posture: 176.6815928005713
  solve_time_s: 13.367771397999604
  iterations: 17
  sha256:
    gait_p0_80_vy_p0_30_h_m0_10.yaml: 90c05f37d71c17a343bd27c95a8d6e1e59d833c46e15db4d4a89f875a303a120
    gait_p0_80_vy_p0_30_h_m0_10.npz: 890af8551f63e13434391ddc5200ab43b1212822a9176f5761db876295e29b5e
    gait_p0_80_vy_p0_30_h_m0_10_fit.npz: 516c6739dd05c5cf782ac5d1b7460c846316db520d1a49aa1b719ce5c8500413
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: 1.0
  problem_key: 435502b777d6a4b8
  stem: gait_p1_00_vy_p0_30_h_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.20 m/s, h -0.10 m
  cost:
    total: 4858.751550176825
    torque: 4679.047650313397
    posture: 179.70389986342792
  solve_time_s: 3.843701116995362
  iterations: 14
  sha256:
    gait_p1_00_vy_p0_30_h_m0_10.yaml: b6c92aff18236aaf27b9233926a21d8817169fa09f475fbd0b93c58825b8019f
    gait_p1_00_vy_p0_30_h_m0_10.npz: 543d8931095be153850e492320af5449bb6539f1d0ac98793c69df1605908ec7
    gait_p1_00_vy_p0_30_h_m0_10_fit.npz: aa8d7360cd13f206dddfb55356c342dab36abc27696992e0845698582c276992
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.3
    step_height_m: -0.1
  worker: vm:2238
- speed_mps: -1.0
  problem_key: c93ed22693289687
  stem: gait_m1_00_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4356.458731412865
    torque: 4178.251088855308
    posture: 178.2076425575564
  solve_time_s: 24.82846375299414
  iterations: 26
  sha256:
    gait_m1_00_vy_p0_30_h_m0_05.yaml: c7324d96928000a553faa4b7360a3ab133a6adf310b76587ceec9dc9cd21c0e4
    gait_m1_00_vy_p0_30_h_m0_05.npz: b99dc277f31aff5feab885cf1737e5834b254bd30b7d01fa1947afa3792a1a5f
    gait_m1_00_vy_p0_30_h_m0_05_fit.npz: 0c0bcc1c476db991f96b034614c9d5bb27e015a641d17538c5b663b6dd7ba69b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 3e40da2015e46422
  stem: gait_m0_80_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4214.687278114506
    torque: 4040.27538802277
    posture: 174.41189009173598
  solve_time_s: 18.694566770005622
  iterations: 18
  sha256:
    gait_m0_80_vy_p0_30_h_m0_05.yaml: 90a3dad1342a6414ade918d83b74905e545bea37d327d704accee205f7e2ffe6
    gait_m0_80_vy_p0_30_h_m0_05.npz: 0595f8138e2573b655ada5453f45c1d36dbb0dd90d3f6946326492ca804110b4
    gait_m0_80_vy_p0_30_h_m0_05_fit.npz: bd8e792c62f09f746281950aef7faf8f5712a6cebf14799fcecd5f77afde40a0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:29669
- speed_mps: -0.6
  problem_key: 8b48e83c68390a5f
  stem: gait_m0_60_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.20 m/s, h -0.05 m; pair re-solved
  cost:
    total: 4125.905992201249
    torque: 3960.955415951595
    posture: 164.9505762496544
  solve_time_s: 21.31714468500286
  iterations: 17
  sha256:
    gait_m0_60_vy_p0_30_h_m0_05.yaml: 00f59ae3050d22074724145b7fc8c0d575a8d6ddcce8af83f2bf173eb9809ff5
    gait_m0_60_vy_p0_30_h_m0_05.npz: 18862850b0fed4b82b5881cc77f6cc58f6c7c212fe06919f7e929add28d3cdda
    gait_m0_60_vy_p0_30_h_m0_05_fit.npz: 5c42b195de5e2ce3544051e46047285bebd66a1840e3da772567eab91a3fea56
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:9492
- speed_mps: -0.5
  problem_key: 865254c403fc44d0
  stem: gait_m0_50_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of -0.50 m/s, vy -0.30 m/s, h -0.05 m (was warm from
    -0.50 m/s, vy -0.30 m/s, h -0.05 m)
  cost:
    total: 4104.737974480958
    torque: 3954.1333977109607
    posture: 150.60457676999684
  solve_time_s: 2.9788283800007775
  iterations: 12
  sha256:
    gait_m0_50_vy_p0_30_h_m0_05.yaml: 74b6ea83d2e1cbd3f82695cf3b5ab056a67deb5af9f40026db709d4557f69f07
    gait_m0_50_vy_p0_30_h_m0_05.npz: 31aa14ff8d2ac1042037d33f4d3de50388d527cfff79b98e503a19844bcb6b56
    gait_m0_50_vy_p0_30_h_m0_05_fit.npz: 20ed8440229722733df11bf04b2735de7c7d2f0b3971f06f4804474f3b895f59
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:9949
- speed_mps: -0.4
  problem_key: 4ba28675aafbfba6
  stem: gait_m0_40_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4149.003123195841
    torque: 4042.541945553722
    posture: 106.46117764211878
  solve_time_s: 8.00487178700132
  iterations: 15
  sha256:
    gait_m0_40_vy_p0_30_h_m0_05.yaml: c28e68922a4f22b9a7727c6d8a132196cf4164e20c2a4b01b6772c27ee15dfda
    gait_m0_40_vy_p0_30_h_m0_05.npz: 8de1ac641d63db66f2619129c5472e46b62880ec92cd46ca28589c11581a6fd6
    gait_m0_40_vy_p0_30_h_m0_05_fit.npz: 7a7b378d5c9cbc4b65c7af817507acdef29b3b65d3017212c6aedf483680c589
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: -0.2
  problem_key: adef709262a2b068
  stem: gait_m0_20_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4250.898638468334
    torque: 4141.7679256293495
    posture: 109.13071283898381
  solve_time_s: 6.953274532002979
  iterations: 9
  sha256:
    gait_m0_20_vy_p0_30_h_m0_05.yaml: 8ad5969a29f9670416816908ae8cba4dd2f1f69b6ceb41b987e069c66cf1fa1b
    gait_m0_20_vy_p0_30_h_m0_05.npz: 46283bf5206feeb8c9afdf8bd7de8153c125c2c587c994159b1f0dc30df6ec3e
    gait_m0_20_vy_p0_30_h_m0_05_fit.npz: ad8ee58634ef9100ab5d4870cbf11c20053d23648e44a156533f21856232b41e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.0
  problem_key: e5a68d80ba81bfe0
  stem: gait_p0_00_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4300.66845683159
    torque: 4185.078989059089
    posture: 115.58946777250156
  solve_time_s: 5.757419697998557
  iterations: 9
  sha256:
    gait_p0_00_vy_p0_30_h_m0_05.yaml: 5d777408454101cccd1b3c3a69c6d63abe99a86f6607263dcea156a9a67601c2
    gait_p0_00_vy_p0_30_h_m0_05.npz: 9b7e56d00b12cd88c0e5e32395bf912db474ac030dfc3250671d2b45cedc3fef
    gait_p0_00_vy_p0_30_h_m0_05_fit.npz: 672a0e87baefc84814cbf307897130e6c59974214f58ed7230611e9214645b9a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.2
  problem_key: 41c6a2e31fda7005
  stem: gait_p0_20_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4297.420532006772
    torque: 4187.019882976216
    posture: 110.40064903055693
  solve_time_s: 4.567832355001883
  iterations: 13
  sha256:
    gait_p0_20_vy_p0_30_h_m0_05.yaml: bb94bc9c97b18347a2c78077e10f79ed6d3642440b1063e0498d9871c70244d8
    gait_p0_20_vy_p0_30_h_m0_05.npz: fd7a8746185f3f3d9ca714eafcd820d6f409ca1ed5557a954c3d62a5839307b2
    gait_p0_20_vy_p0_30_h_m0_05_fit.npz: 0416bd9af0b2addbb1692830c8a0d49aea317b21da466bdef8fe5eb573848966
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.4
  problem_key: 42cc51a9f2597b18
  stem: gait_p0_40_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4240.649513561736
    torque: 4132.4900816509935
    posture: 108.15943191074251
  solve_time_s: 11.498971314998926
  iterations: 19
  sha256:
    gait_p0_40_vy_p0_30_h_m0_05.yaml: 13e59e4799e34148701ff26b6e67c55568d30df8db52cd7c00d9fdf4f8f65f67
    gait_p0_40_vy_p0_30_h_m0_05.npz: 869b05e646b07fca0a261a4b557debb74c9abedd239f092bb2cf468f4b497c3a
    gait_p0_40_vy_p0_30_h_m0_05_fit.npz: 9cd421e9479183b225a448582d25a3379ef856ffb876c2774ef4f56cf9ba9ef9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.5
  problem_key: 92a73f2216ef7913
  stem: gait_p0_50_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s, h -0.05 m; pair re-solved
  cost:
    total: 4216.6225897811055
    torque: 4064.4497852997397
    posture: 152.1728044813663
  solve_time_s: 4.185357615002431
  iterations: 11
  sha256:
    gait_p0_50_vy_p0_30_h_m0_05.yaml: e85fb82cf928aa06234331a1b5db0375feeec189da2e1c75c80cdf61be9368fc
    gait_p0_50_vy_p0_30_h_m0_05.npz: 569006b8872eeb5fa13c7da1eae2311152851d709c694365986c9565a4432c3d
    gait_p0_50_vy_p0_30_h_m0_05_fit.npz: ed2075f0cac94be6206e005be3c5c6c19247ae5c1a6f44c2d0d4e34f7d4fefd9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:9949
- speed_mps: 0.6
  problem_key: 7e0e7e995ef30b72
  stem: gait_p0_60_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4260.636591066471
    torque: 4094.1085258392086
    posture: 166.52806522726206
  solve_time_s: 7.6980078339984175
  iterations: 11
  sha256:
    gait_p0_60_vy_p0_30_h_m0_05.yaml: 4bc893488fdce546887014ac5c9d951f9435872e20145ded65627db038a5894d
    gait_p0_60_vy_p0_30_h_m0_05.npz: b083f9d5be4e3bf352a0e10262afebd2ebd18c5066f078b8b09f18d0e0b13eae
    gait_p0_60_vy_p0_30_h_m0_05_fit.npz: 5a425c687990be5069d3fb8253684b5b5475d20c9ca03c1d2fc03409bfa626b5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 0.8
  problem_key: 03c4d06d30c88664
  stem: gait_p0_80_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4388.815944656986
    torque: 4215.092413136155
    posture: 173.72353152082962
  solve_time_s: 8.886177643995325
  iterations: 13
  sha256:
    gait_p0_80_vy_p0_30_h_m0_05.yaml: cffac00f8a67bde16e446eac31b7cd39d790aee85c4c124accaba38a40cf674c
    gait_p0_80_vy_p0_30_h_m0_05.npz: ae0aea3bff143dc66bfbb8fe216fb0f1f82785acc4d7a834690edee2f14a448b
    gait_p0_80_vy_p0_30_h_m0_05_fit.npz: e4f8f4ddd260ab207eec01fd29c637320e4b6843d197cdf619a6c9c8582bd9ea
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: 1.0
  problem_key: d0dc78ae38c141d2
  stem: gait_p1_00_vy_p0_30_h_m0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.20 m/s, h -0.05 m
  cost:
    total: 4552.893295641852
    torque: 4375.654570677096
    posture: 177.23872496475718
  solve_time_s: 2.8152090290022898
  iterations: 12
  sha256:
    gait_p1_00_vy_p0_30_h_m0_05.yaml: cf95d01e13e729165c038de6dd2f41ab8b32e4a1df08f09443c0ab1db72b2dd6
    gait_p1_00_vy_p0_30_h_m0_05.npz: 36853d50e0fead8bc7456fb176163eb7d6388731633c3db4eda52afd91401a77
    gait_p1_00_vy_p0_30_h_m0_05_fit.npz: b214f5161cbee4844739321adc4e7b36d205d865ae7eb8ea0f8559b25c2d7d7a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.3
    step_height_m: -0.05
  worker: vm:2238
- speed_mps: -1.0
  problem_key: deac1a3a6afd508b
  stem: gait_m1_00_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.20 m/s
  cost:
    total: 4121.668192065504
    torque: 3951.838435777039
    posture: 169.8297562884643
  solve_time_s: 7.384217895996699
  iterations: 19
  sha256:
    gait_m1_00_vy_p0_30.yaml: faf8a7f5345d8a507a5f8ece7e51995c89572cad022b219ca8a3979c9f58b05a
    gait_m1_00_vy_p0_30.npz: 4ccf92c8aa24b6fdb0fdda1bafb08d99c90986107d09fe36a7b143641bbcaa46
    gait_m1_00_vy_p0_30_fit.npz: 15537afaee2fa2876fd719eb57042c7ee178a82efdf70637409e0fdaf5214218
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:29669
- speed_mps: -0.8
  problem_key: e457adc5a5545158
  stem: gait_m0_80_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.20 m/s
  cost:
    total: 3962.1846717859853
    torque: 3794.3315697344724
    posture: 167.8531020515129
  solve_time_s: 22.124562359000265
  iterations: 16
  sha256:
    gait_m0_80_vy_p0_30.yaml: 4a29b7de91d6adffbf6257e6b8a00878689d95a9fe2d8e866ca4d4e501146bb5
    gait_m0_80_vy_p0_30.npz: 72ba06727036ee5fc577da00ec1860abdffa0edd4ca6030b4533c7c871ba9270
    gait_m0_80_vy_p0_30_fit.npz: 8174b052b73c5058b19047d179e4501ec3955bef6b865dd413a33e7a54ebcd86
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:29669
- speed_mps: -0.6
  problem_key: d48b825cb5b9d4dc
  stem: gait_m0_60_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.20 m/s
  cost:
    total: 3854.4494003968543
    torque: 3693.9148230274513
    posture: 160.53457736940308
  solve_time_s: 10.2856677499949
  iterations: 14
  sha256:
    gait_m0_60_vy_p0_30.yaml: db4a19c55742e2c31bfd2d43d38eb72451917467ce4cd5d0165d65295383cd9c
    gait_m0_60_vy_p0_30.npz: e071df766f45aee5c6cd5ab0d2020c7fcaa6fce651469af7266d305b484adae3
    gait_m0_60_vy_p0_30_fit.npz: 5e90618da9ba913323d451bc55e0ed836a1fd049d334fc9ea426ca93cd31b963
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: -0.5
  problem_key: 03c72fe619b503e1
  stem: gait_m0_50_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s, vy -0.30 m/s; pair re-solved
  cost:
    total: 3824.0650029683475
    torque: 3676.914562152597
    posture: 147.15044081575053
  solve_time_s: 3.9444936780055286
  iterations: 15
  sha256:
    gait_m0_50_vy_p0_30.yaml: 3362cefbaae8a1db5234ed7541609e544a608bc2189692eb4d5dde286539bc66
    gait_m0_50_vy_p0_30.npz: bb3d50199c2aef808516f3a692950616b1adf8545b32f9131b6bb539b2e37c12
    gait_m0_50_vy_p0_30_fit.npz: c466870e5596d5446a982aad996f6ded2a300cfe4eb782a9e7c206977083d0e5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:9949
- speed_mps: -0.4
  problem_key: 8a7b987bb2b58658
  stem: gait_m0_40_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of -0.40 m/s, vy -0.30 m/s (was warm from -0.40 m/s,
    vy +0.20 m/s)
  cost:
    total: 3864.7671301661926
    torque: 3765.8688735120677
    posture: 98.89825665412528
  solve_time_s: 10.214797706001264
  iterations: 12
  sha256:
    gait_m0_40_vy_p0_30.yaml: c15767277c074538f49995392bf31d5a92bda470305c5c1835e29a301fc60390
    gait_m0_40_vy_p0_30.npz: afa6a91fdac1f7d72e33a581191b47e87964d188cc1bc403e2e3717201461215
    gait_m0_40_vy_p0_30_fit.npz: 78857dd7bc30927b5b747e3d3e255361dffdebe867d1b1b49f988331bfa8e2ba
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:9489
- speed_mps: -0.2
  problem_key: 66fa4a28c3aa4bbd
  stem: gait_m0_20_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.20 m/s
  cost:
    total: 3959.3082810587653
    torque: 3859.989156863162
    posture: 99.31912419560342
  solve_time_s: 9.467952171995421
  iterations: 12
  sha256:
    gait_m0_20_vy_p0_30.yaml: 721b032fcc01b1317b4283885adc72472546be370d7175c2b58a3e9929ff1b75
    gait_m0_20_vy_p0_30.npz: 7c2ea81d2a27f0a2cf71491fedc83340515bc40ca2fc29d4ff44cc10890c5afe
    gait_m0_20_vy_p0_30_fit.npz: b789f483489b21c766610195b76dc592e228e95208217abd0aafc73caad1e569
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.0
  problem_key: fac3796afbf2d462
  stem: gait_p0_00_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.20 m/s
  cost:
    total: 4003.490514064402
    torque: 3898.3462586686082
    posture: 105.14425539579328
  solve_time_s: 8.400365255998622
  iterations: 11
  sha256:
    gait_p0_00_vy_p0_30.yaml: 0bed97745e20fb06b7ab8886b480c617ff3ac0dd0e00b80459587cc5dcba99c8
    gait_p0_00_vy_p0_30.npz: c31d06b5a5559cdf90682139c68ee57d05b0368d64345c3f642ac91eedf037bb
    gait_p0_00_vy_p0_30_fit.npz: e320aa75986592b033e5181a9b0beb4f00ac7939846d679bde7bb4e17c557096
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.2
  problem_key: 93cc424886e36e19
  stem: gait_p0_20_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.20 m/s
  cost:
    total: 3992.5656132427557
    torque: 3892.3419813461956
    posture: 100.22363189655988
  solve_time_s: 7.029135949000192
  iterations: 11
  sha256:
    gait_p0_20_vy_p0_30.yaml: c703c50ab3c09de28f407a8583b30031f77f9435f3bcda1cbe63313059b1f13e
    gait_p0_20_vy_p0_30.npz: bd19e2de930905b43e6b4951d3c38d2814558ab5c79aa3a1dc14eb94446c8c22
    gait_p0_20_vy_p0_30_fit.npz: 7f43a01f476035bb4929c9318a8450494f4ff74f3daf51df6aca19ffaed14dda
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.4
  problem_key: 6fb8c339a54a17a2
  stem: gait_p0_40_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.20 m/s
  cost:
    total: 3928.4708835666443
    torque: 3829.531957841741
    posture: 98.93892572490321
  solve_time_s: 6.546311234000314
  iterations: 12
  sha256:
    gait_p0_40_vy_p0_30.yaml: 6d0e8ce82c25b7562fd40f2aaa1c4d7c9398b83937f4b37b4c1e88b836e47b70
    gait_p0_40_vy_p0_30.npz: 2dce1a1b0cb0cd5e5195f2b4c745148c55924754268856fff62af5cf2b804f5c
    gait_p0_40_vy_p0_30_fit.npz: 86bde29dfc9e8c45240cb86f5f7709b3e5a9f584907ce13bb0681d957f436541
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.5
  problem_key: 15ef1167ae2de8c5
  stem: gait_p0_50_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s; pair re-solved
  cost:
    total: 3904.3713525398953
    torque: 3761.722655007593
    posture: 142.64869753230215
  solve_time_s: 3.9420266109955264
  iterations: 14
  sha256:
    gait_p0_50_vy_p0_30.yaml: c9629f80ccfc04262bf9df6c574a8f3da05d6c42f91ce17c9660f5954459b810
    gait_p0_50_vy_p0_30.npz: 08086281dcf216fee1c8b7976ffcad16734d36a2131c22c71fcebf880fde4b76
    gait_p0_50_vy_p0_30_fit.npz: d51387c7b100274df8c0a9bb335aa787e0845954107d5198dbf2684ad70b0f51
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:9949
- speed_mps: 0.6
  problem_key: 760036c189949c5f
  stem: gait_p0_60_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.20 m/s
  cost:
    total: 3950.4630616294653
    torque: 3790.4941495062076
    posture: 159.968912123258
  solve_time_s: 11.031040298003063
  iterations: 15
  sha256:
    gait_p0_60_vy_p0_30.yaml: 9bd7053f40614ce5bd00c0d9e0979adc8f10895e49b6ac10f3f00bc3d8b72acf
    gait_p0_60_vy_p0_30.npz: 3980a7f13d9f728f2d22eba8f46f1d6f05d289113e92737cc7c4a27e5440f0e2
    gait_p0_60_vy_p0_30_fit.npz: 4054c5877d52a47be55ba2c03d67f079fc1d9ab4bac7c2c259fc2a34e9c1241a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 0.8
  problem_key: 6517c9777974f050
  stem: gait_p0_80_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.20 m/s
  cost:
    total: 4091.308010692357
    torque: 3923.050019623382
    posture: 168.25799106897537
  solve_time_s: 11.57807813600084
  iterations: 15
  sha256:
    gait_p0_80_vy_p0_30.yaml: d3fbbef97c89f4486fd3e462238f759fe6640f1c0137efebe2fdb6f12f54af33
    gait_p0_80_vy_p0_30.npz: 98f592174611f460d394c7923b7b6013fe7e26a4bb39189cbc0148db21c162df
    gait_p0_80_vy_p0_30_fit.npz: d036f27c26b5a457ea2f7ff6fe55caa53253bb39d9efb2fee899036fce94584c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: 1.0
  problem_key: fb253f390453f6c7
  stem: gait_p1_00_vy_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.20 m/s
  cost:
    total: 4276.813018512294
    torque: 4102.542040861281
    posture: 174.27097765101297
  solve_time_s: 9.680394738003088
  iterations: 13
  sha256:
    gait_p1_00_vy_p0_30.yaml: ea23e867c2911d6c1d05cbe64ab43826dda8b8e5ed45f36b5217a07f9e514c0b
    gait_p1_00_vy_p0_30.npz: 4d448b79081c27c0b74a3b858888e03e38fc2155d4c75787286e84b620980033
    gait_p1_00_vy_p0_30_fit.npz: b6844288ffdfa35adfac9f5a47ceca88c3d23f959a6aeea0c0f5c1edbd0b5e22
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.3
    step_height_m: 0.0
  worker: vm:2238
- speed_mps: -1.0
  problem_key: 3627db5812d54337
  stem: gait_m1_00_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4563.606763817811
    torque: 4392.977705025635
    posture: 170.62905879217607
  solve_time_s: 20.310903566998604
  iterations: 26
  sha256:
    gait_m1_00_vy_p0_30_h_p0_05.yaml: 605912dbaf765147e8cee2359fedda9272dfb3d7225775cdc2fa40cf614449aa
    gait_m1_00_vy_p0_30_h_p0_05.npz: 7223ee738e5d9e53afbc8bb9eda5db69906595494ff9998f1ed96abc66dc8e1a
    gait_m1_00_vy_p0_30_h_p0_05_fit.npz: bbc6aaccb9601035470f37d050e066b9526d1062d8e44a363c2f7ef13c0bac25
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:29669
- speed_mps: -0.8
  problem_key: cbe908eea5fe98a8
  stem: gait_m0_80_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4410.222842634993
    torque: 4241.035695238053
    posture: 169.18714739693976
  solve_time_s: 15.370021592003468
  iterations: 15
  sha256:
    gait_m0_80_vy_p0_30_h_p0_05.yaml: 1dcd65a4052d71ec11d61f4fc86b12dba6b11f359649ff6982ac7dc5e72d098f
    gait_m0_80_vy_p0_30_h_p0_05.npz: 552b3b239a3fd5964ee82d0e15d6c678c8c40eff19e7dac3b245cf54d92b9788
    gait_m0_80_vy_p0_30_h_p0_05_fit.npz: 68737414622c3938e322bd5a96d7e43801d134979130e5817750a3a98ae2b823
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:29669
- speed_mps: -0.6
  problem_key: 9839eee36eb49e11
  stem: gait_m0_60_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4306.94518914633
    torque: 4144.751904854027
    posture: 162.1932842923033
  solve_time_s: 36.98529415899975
  iterations: 29
  sha256:
    gait_m0_60_vy_p0_30_h_p0_05.yaml: 0b07fbafe8fd995385ff63ca4d760d506b1b2ee09c6e9627d047d5d9f649ca5a
    gait_m0_60_vy_p0_30_h_p0_05.npz: fb0d65434e25ac7c0a9414fb2ad3c38e2bfbea59b3b201f9247374564b6c9bcf
    gait_m0_60_vy_p0_30_h_p0_05_fit.npz: b1472a0fe9fe7035a586a1c1da1dc6c7c197bd168acb5a8fc66c36814e6d30c4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: -0.5
  problem_key: aa3afd4f72096383
  stem: gait_m0_50_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of -0.50 m/s, vy -0.30 m/s, h +0.05 m (was warm from
    -0.50 m/s, vy -0.30 m/s, h +0.05 m)
  cost:
    total: 4277.9417598280215
    torque: 4130.452539922617
    posture: 147.4892199054044
  solve_time_s: 2.9077042610006174
  iterations: 11
  sha256:
    gait_m0_50_vy_p0_30_h_p0_05.yaml: 1a9f4c0036741c6e58d448e25b5f4b03a646c37ec2d58e009b37e5b54df05c8f
    gait_m0_50_vy_p0_30_h_p0_05.npz: 9b8fca7ab91179b94beb9c8379415d5255eee9a3a056e495dd4150686da4f260
    gait_m0_50_vy_p0_30_h_p0_05_fit.npz: 6f61f09a3de0d888d58c437b494e97fb92ff7f2f7ee65c5a3b8fa8ca564ef91e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:9949
- speed_mps: -0.4
  problem_key: 22c8b01fdbaca24b
  stem: gait_m0_40_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4308.4870965206455
    torque: 4201.548479778134
    posture: 106.93861674251204
  solve_time_s: 10.416876264003804
  iterations: 13
  sha256:
    gait_m0_40_vy_p0_30_h_p0_05.yaml: 93a85cd458824c8f612edf7373d616d2ca107ece022129a2847f620768414be9
    gait_m0_40_vy_p0_30_h_p0_05.npz: 560bd542bf0de9d85fd97faf37c7774e66b332ec567394ec6f00166a76e5f3f1
    gait_m0_40_vy_p0_30_h_p0_05_fit.npz: efc68d2ccc657f23acbc0456b56c9c5313a0a1da000b2d3770e054f9b56b90de
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: -0.2
  problem_key: b52d1374383a048b
  stem: gait_m0_20_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4393.350831303067
    torque: 4284.6211872409785
    posture: 108.72964406208764
  solve_time_s: 7.07281306200457
  iterations: 10
  sha256:
    gait_m0_20_vy_p0_30_h_p0_05.yaml: 71bfd501fbc4d2148cf25a605ab249cde8ca9aee37298279fb91f1720d7d7226
    gait_m0_20_vy_p0_30_h_p0_05.npz: 658ab9b4dd23c75c43957bbe1c7b32436fdd750d65c0b8d284eaeaa423ffbd68
    gait_m0_20_vy_p0_30_h_p0_05_fit.npz: c9c73677f6c1070a0ec228a10a82d539574670e0eff883db727b4d0e91181267
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.0
  problem_key: a210fd997e9548a7
  stem: gait_p0_00_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4432.966567821761
    torque: 4318.345348845983
    posture: 114.62121897577732
  solve_time_s: 4.515253969999321
  iterations: 7
  sha256:
    gait_p0_00_vy_p0_30_h_p0_05.yaml: 33d06ab712b831c43a2a58aa8879de87adf2b22949bbf2cab2c6c5e46f64635a
    gait_p0_00_vy_p0_30_h_p0_05.npz: 102e12be52a19af0b58365735851891a8cb02518c96c030d57deabab6a21d4c4
    gait_p0_00_vy_p0_30_h_p0_05_fit.npz: 98677bfbaba0d997edc07c91bf12bd2fbebf8342f8b0b9f61fa9cd4a6e1786b6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.2
  problem_key: c5863318e4ca8f91
  stem: gait_p0_20_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4424.443541060718
    torque: 4314.886962703116
    posture: 109.55657835760132
  solve_time_s: 4.010522659998969
  iterations: 7
  sha256:
    gait_p0_20_vy_p0_30_h_p0_05.yaml: faf9b06bd96942e8e872526ca775825f1e73baee4890a8ce47674fa8c50b06a9
    gait_p0_20_vy_p0_30_h_p0_05.npz: 412fbb4dc99479f678d2a271bb822c9c6b1f674fb87e72fc62c92f83d06b3de7
    gait_p0_20_vy_p0_30_h_p0_05_fit.npz: 39d08a76b116c196fc9d2fbe77ad5d9f7fa5a7261901685c9eb3a598cf8c1c4b
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.4
  problem_key: f7b2889fcd9a9852
  stem: gait_p0_40_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4368.486374008175
    torque: 4260.220724819757
    posture: 108.26564918841652
  solve_time_s: 8.638591775998066
  iterations: 12
  sha256:
    gait_p0_40_vy_p0_30_h_p0_05.yaml: f092e89b30a0c3e3f4f7a76d315a3eecf48a1959207328204ecf6ff927a73f67
    gait_p0_40_vy_p0_30_h_p0_05.npz: 775d24adcdbc60b6439bac3b58d953bf522da95178655b47a5085409c78ccda1
    gait_p0_40_vy_p0_30_h_p0_05_fit.npz: 6fc989bcd5e42feb08c6ff8c8a90ae82ff09e9e6fdc10c4145ec57938b24cc5a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.5
  problem_key: 6e178cbfc822d6f8
  stem: gait_p0_50_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s, h +0.05 m; pair re-solved
  cost:
    total: 4353.099921443317
    torque: 4205.005143589031
    posture: 148.09477785428527
  solve_time_s: 2.6730328659905354
  iterations: 10
  sha256:
    gait_p0_50_vy_p0_30_h_p0_05.yaml: 312adff6b9ae4169d2acd704527682b7d1c8bb80fabedf619b5bb72d781cf838
    gait_p0_50_vy_p0_30_h_p0_05.npz: 4f9842ce676075e88a59e7e7018cc4553415aec2d552608ac85560d9345c445a
    gait_p0_50_vy_p0_30_h_p0_05_fit.npz: 68c21de2af59b1cfa2e3f337211768de90b843d04b61915af2c9df071f5d8398
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:9949
- speed_mps: 0.6
  problem_key: 3881e9505374ec25
  stem: gait_p0_60_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4397.510281827968
    torque: 4234.037119422228
    posture: 163.4731624057415
  solve_time_s: 9.191573398995388
  iterations: 12
  sha256:
    gait_p0_60_vy_p0_30_h_p0_05.yaml: 940e68bd17dd8bb26292b333b42b68955163d796532a37d668a37d2d82bed1c8
    gait_p0_60_vy_p0_30_h_p0_05.npz: 3b170674e29edc98a9993939a90eae50651e6e77d6585d4a4e0962a6369b369a
    gait_p0_60_vy_p0_30_h_p0_05_fit.npz: 6d4b6fd9510e98db541a438a0823600a61e3767ac036a8e72375c0ed78d8c0c0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 0.8
  problem_key: de1e00dee5795cf4
  stem: gait_p0_80_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.20 m/s, h +0.05 m
  cost:
    total: 4532.222179560045
    torque: 4356.326660519009
    posture: 175.89551904103632
  solve_time_s: 9.886118097994768
  iterations: 12
  sha256:
    gait_p0_80_vy_p0_30_h_p0_05.yaml: 85fb4e39fa64cca0e412ad92e9c7aebfc5c52118a765433bae93a2146c7a1a86
    gait_p0_80_vy_p0_30_h_p0_05.npz: fe08166e3fae1e68e347c559ae5a594d134fb667bb29fe29bab3595f732d08fe
    gait_p0_80_vy_p0_30_h_p0_05_fit.npz: da11141f4438c583b132f3e03abeea0f24d51f2c8ab42204c387bd90e27d9f39
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:2238
- speed_mps: 1.0
  problem_key: dc88f4b3d82e2ed8
  stem: gait_p1_00_vy_p0_30_h_p0_05
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of +1.00 m/s, vy -0.30 m/s, h +0.05 m (was warm from
    +1.00 m/s, vy +0.20 m/s, h +0.05 m)
  cost:
    total: 4711.1119643778675
    torque: 4527.118950139222
    posture: 183.99301423864677
  solve_time_s: 13.288504336996994
  iterations: 13
  sha256:
    gait_p1_00_vy_p0_30_h_p0_05.yaml: 35f9dc246893861a0e8fc44a106267ff1ab9697bf1dd7019ab81389db697813c
    gait_p1_00_vy_p0_30_h_p0_05.npz: d542c21f04e6a9f0f470d9f88436188232be21eb9181fb5ba92f1cde81dee5b4
    gait_p1_00_vy_p0_30_h_p0_05_fit.npz: 123b0d21e66ac842037b586c058e40a6646858a4527d67f94be22bd98c3d13e8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.3
    step_height_m: 0.05
  worker: vm:9492
- speed_mps: -1.0
  problem_key: 7658d860e3b86ccc
  stem: gait_m1_00_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -1.00 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4988.396337939026
    torque: 4814.314496169656
    posture: 174.08184176937036
  solve_time_s: 35.74201422499755
  iterations: 33
  sha256:
    gait_m1_00_vy_p0_30_h_p0_10.yaml: 826fa6d67536fd3ecd94734bf1775952192128bd8ea07e90c0f9e8608f0e4708
    gait_m1_00_vy_p0_30_h_p0_10.npz: cf4757c085015e6be32b7e8343d6b699f3067b08054c01388c377a42cf4c1cd4
    gait_m1_00_vy_p0_30_h_p0_10_fit.npz: 09957c305a74837bfa1c81a4df21f68940fdc10db98182b7c68a0e121e068c1c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:29669
- speed_mps: -0.8
  problem_key: 6fd9db3641211ebf
  stem: gait_m0_80_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4838.321693979146
    torque: 4665.886283679476
    posture: 172.43541029966957
  solve_time_s: 11.797669853993284
  iterations: 21
  sha256:
    gait_m0_80_vy_p0_30_h_p0_10.yaml: c9e36a31135d9aaa3de7ba4f750fb0e7c0e042d24823f163903f3483ae71d9d7
    gait_m0_80_vy_p0_30_h_p0_10.npz: 957ae06eee8c7c95a2b9672ededbb093924868c842f0f8f0da7e80a48f3072f6
    gait_m0_80_vy_p0_30_h_p0_10_fit.npz: b68912d6e841153ed5db230a4e4d87a0dbfff4fb9eea729a78b1f0fe6f108458
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:29669
- speed_mps: -0.6
  problem_key: 46c3f4607643aed8
  stem: gait_m0_60_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of -0.60 m/s, vy -0.30 m/s, h +0.10 m (was warm from
    -0.60 m/s, vy +0.20 m/s, h +0.10 m)
  cost:
    total: 4737.983122587744
    torque: 4575.129387916109
    posture: 162.8537346716351
  solve_time_s: 13.222724792001827
  iterations: 11
  sha256:
    gait_m0_60_vy_p0_30_h_p0_10.yaml: 37731be941583757e57d9ab0d6ac1836e6d70a24626d81f27408cc508fe2e3f4
    gait_m0_60_vy_p0_30_h_p0_10.npz: 175ac0799eb394867d144358ee2b8d88412c2812815cfa80cb45dd10ad3bd4da
    gait_m0_60_vy_p0_30_h_p0_10_fit.npz: 2dee6743b0da40104e66e0509a93e054f263cdb8b59fb0be52f01145a158f991
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:9489
- speed_mps: -0.5
  problem_key: bf81ee1f1f5e4784
  stem: gait_m0_50_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: the other step of -0.50 m/s, vy -0.30 m/s, h +0.10 m (was warm from
    -0.50 m/s, vy -0.30 m/s, h +0.10 m)
  cost:
    total: 4710.543943182658
    torque: 4562.937961109714
    posture: 147.6059820729441
  solve_time_s: 2.5463724650035147
  iterations: 10
  sha256:
    gait_m0_50_vy_p0_30_h_p0_10.yaml: 0f1418c7c4cf65b2e6c6b6f6123578a07d90e8618e33c1a5110003edda0588ac
    gait_m0_50_vy_p0_30_h_p0_10.npz: 53814874360117225c8047b2bf208655dc77a6004b059c27ce18a445ee0c4c34
    gait_m0_50_vy_p0_30_h_p0_10_fit.npz: 85742c68a5dbc8d4221dcf46623f33bf12dc3dfccddcf51b2a46a4daf94bcab6
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:9949
- speed_mps: -0.4
  problem_key: 33b4e8c0555904c4
  stem: gait_m0_40_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4737.020402705055
    torque: 4625.5825368804835
    posture: 111.43786582457092
  solve_time_s: 8.198313418994076
  iterations: 16
  sha256:
    gait_m0_40_vy_p0_30_h_p0_10.yaml: ba435e77ca2dc09e7b57b0a679cf96f3edc2a6169f8d0067b4ccf35a053c287b
    gait_m0_40_vy_p0_30_h_p0_10.npz: 6d9da0f4d15b9bace81fa6897a4b2ebf2155cb18e48dfbd23567b11ed2b75339
    gait_m0_40_vy_p0_30_h_p0_10_fit.npz: 633968312143ccf5cce24e34f16a335924b1a924692a1b102dcdb7049d7f74db
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: -0.2
  problem_key: d59fc595bc3aa690
  stem: gait_m0_20_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4820.998541536963
    torque: 4706.73214312228
    posture: 114.26639841468267
  solve_time_s: 3.8712641689999145
  iterations: 9
  sha256:
    gait_m0_20_vy_p0_30_h_p0_10.yaml: cfcf8a315bfab3c0aeaaa5aecb248da9e4fccdc9a9338beef1fdc309a8a3dfe7
    gait_m0_20_vy_p0_30_h_p0_10.npz: 63fc46885cd4b78fac1f52172f71c84b5f8979b1f134211e280bcd2718c9af7d
    gait_m0_20_vy_p0_30_h_p0_10_fit.npz: e06bd72017ceaf17be4c9624e5c0e8ae8c0066abb97a026e01fb2fe17a0439aa
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.0
  problem_key: 4cc71c8e8374d463
  stem: gait_p0_00_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4861.907808921021
    torque: 4741.109063159891
    posture: 120.79874576113005
  solve_time_s: 3.5973847639979795
  iterations: 7
  sha256:
    gait_p0_00_vy_p0_30_h_p0_10.yaml: 7678c0b2e4b869524ba1dc4f36a3565bb554089d3408a3d78b94da0f52b4251e
    gait_p0_00_vy_p0_30_h_p0_10.npz: 9f9d876b09aad2ff2ee7f7aff1be8edc559067584822865b131342d4f5d9ec2c
    gait_p0_00_vy_p0_30_h_p0_10_fit.npz: 526fb10d678d11315030a3729f323f90e660d5f22217bdc03ffc47a49062bda7
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.2
  problem_key: 2da5637496bc6b85
  stem: gait_p0_20_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4853.986516263664
    torque: 4737.720646686705
    posture: 116.26586957695955
  solve_time_s: 5.170469322998542
  iterations: 7
  sha256:
    gait_p0_20_vy_p0_30_h_p0_10.yaml: ae3d06e003299d0078212fe8654eb4bcd05e940df9eef9e2e78ec98bc9ca9c39
    gait_p0_20_vy_p0_30_h_p0_10.npz: c73e5a054d4d8ddf8d3904056d2939e517356594e48cb88956b34e8a4d4a71f8
    gait_p0_20_vy_p0_30_h_p0_10_fit.npz: 6729d74594759fdc156cbd0421840f508d103766b4b7b482dca9d4f817e319a8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.4
  problem_key: 3e6d98d7f1bddbf9
  stem: gait_p0_40_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4799.7356312715165
    torque: 4683.978243343228
    posture: 115.75738792828867
  solve_time_s: 13.050853826003731
  iterations: 12
  sha256:
    gait_p0_40_vy_p0_30_h_p0_10.yaml: 99451e2814968ab5a18f4c41799a1a2fdf3c88c5c1422432c104be91e283bc46
    gait_p0_40_vy_p0_30_h_p0_10.npz: f7343c8d3e6e4e8946e889f1003771266efb970b0c4808c7872cd54ef2acdd9d
    gait_p0_40_vy_p0_30_h_p0_10_fit.npz: 6f76b9e8334a34b02e6f37d32299c2b1b259297013907ffe89f428386e303093
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.5
  problem_key: 6ed3a7522a8ac475
  stem: gait_p0_50_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s, vy -0.30 m/s, h +0.10 m; pair re-solved
  cost:
    total: 4790.376736734518
    torque: 4637.526897097279
    posture: 152.8498396372388
  solve_time_s: 2.8555500689981272
  iterations: 9
  sha256:
    gait_p0_50_vy_p0_30_h_p0_10.yaml: ec9d2e7bf876c187612274a5a3630a675c3acbd5261f8ef7139f15017101b95e
    gait_p0_50_vy_p0_30_h_p0_10.npz: 9ffdfd5fad389f69543a62e97451d66652a4fe1619fb8cf737b7862584d4a61d
    gait_p0_50_vy_p0_30_h_p0_10_fit.npz: ebca5fcec3b1e7ff28296c82ae8717d6367fda273b13264ac18fa5caa39bbd45
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:9949
- speed_mps: 0.6
  problem_key: dcae26ad88f077c6
  stem: gait_p0_60_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4834.219356571111
    torque: 4666.932422660655
    posture: 167.28693391045732
  solve_time_s: 8.04042445399682
  iterations: 9
  sha256:
    gait_p0_60_vy_p0_30_h_p0_10.yaml: cbf5df086b00324e00e98727075c7fdd7ccfc1da4f04756a1f1fd52ce407009d
    gait_p0_60_vy_p0_30_h_p0_10.npz: 89076c1795ec31c0edea904df6fe405ed123fb1e8cba811195932f21cc6749c9
    gait_p0_60_vy_p0_30_h_p0_10_fit.npz: 4e8b7a5eb488e214c05648436f7f0eaf33d2cc0aac02ce96c6c359d1f9e43694
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 0.8
  problem_key: ad6df4e0af1ea4a3
  stem: gait_p0_80_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 4966.853211760196
    torque: 4786.160288098361
    posture: 180.69292366183612
  solve_time_s: 10.914448322997487
  iterations: 13
  sha256:
    gait_p0_80_vy_p0_30_h_p0_10.yaml: ffe1d05012388566bd8db7ff33cd99ad2fe1ab7818fa6eda5754b6fe7354e6c7
    gait_p0_80_vy_p0_30_h_p0_10.npz: 3a598f4638460335e8f77cfb5946671b21eaefa0971cac9513ae33b41e91fb8c
    gait_p0_80_vy_p0_30_h_p0_10_fit.npz: 3379fbd4c45f4a33b6485f0f3db4e405c23f354c9e1e93099b294082dca3397c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:2238
- speed_mps: 1.0
  problem_key: 241f87a5e7de3416
  stem: gait_p1_00_vy_p0_30_h_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +1.00 m/s, vy +0.20 m/s, h +0.10 m
  cost:
    total: 5143.781234382399
    torque: 4952.937923754894
    posture: 190.8433106275055
  solve_time_s: 9.303113306996238
  iterations: 15
  sha256:
    gait_p1_00_vy_p0_30_h_p0_10.yaml: 7bb69c3149ec5b826ee15d5829c5d929ed78be990cf6f7b4a454b895d26a4904
    gait_p1_00_vy_p0_30_h_p0_10.npz: f0b3a72c7f7ff904baabfd253dcd4aa255a77fc292d9f184e8153610de94cb54
    gait_p1_00_vy_p0_30_h_p0_10_fit.npz: 738c6b022fef5d3bda57bd9fa53ba3f76f2b7b2ba5ed1f67fa591d0b2fa182cc
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.3
    step_height_m: 0.1
  worker: vm:2238
