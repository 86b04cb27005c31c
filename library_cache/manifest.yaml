format_version: 2
entries:
- speed_mps: -1.0
  problem_key: ff6675cd4ef036f7
  stem: gait_m1_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.90 m/s
  cost:
    total: 4036.247803550063
    torque: 3905.125901519347
    posture: 131.12190203071614
  solve_time_s: 3.690946080998401
  iterations: 37
  sha256:
    gait_m1_00.yaml: e7dc02da462c64edc9fc939a72453cd5ab93236723addf9cde61892c3b53a0c7
    gait_m1_00.npz: 55645312d3dddcc1b65a35f023185f4c939a002c70060f1e3fc37a442eefa031
    gait_m1_00_fit.npz: 0da711503b5d4f832282e17396c4145ffcabed94b92b85870e4fd3c08da4702a
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17988
- speed_mps: -0.9
  problem_key: 3c7aa00d8a1f53fc
  stem: gait_m0_90
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 3949.221968845194
    torque: 3817.884846832809
    posture: 131.33712201238492
  solve_time_s: 3.3017633749987
  iterations: 35
  sha256:
    gait_m0_90.yaml: 6f4c9db6df8d2b7d930996e531a75044d10d77bb4e9a73af30107d23fa2da931
    gait_m0_90.npz: ea9d0caebaebb35cb140fc9d37c119acd07b4f416c5c5dd726935d403f85e7e3
    gait_m0_90_fit.npz: f93f29ccb6860ef154d5a4f1679de66dfdad27e796788a81b6ed24db53de464e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.9
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17985
- speed_mps: -0.8
  problem_key: 664d3f3488a2120a
  stem: gait_m0_80
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.70 m/s
  cost:
    total: 3874.380693048578
    torque: 3743.2622559229717
    posture: 131.11843712560628
  solve_time_s: 3.8590273540030466
  iterations: 25
  sha256:
    gait_m0_80.yaml: 8e8b708532840414baf9fb08e490358619c72d8e0d513aa129dcefb9fd30d582
    gait_m0_80.npz: 4f6bb4656d46f0121f788dec472b639e9e5ae3ed4aa3edcf6a3c1f50f5b64aca
    gait_m0_80_fit.npz: 1df946a2d4c97f17cb8004436aaf7d6abebd50234697f024102cd0c8714b6d64
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17988
- speed_mps: -0.7
  problem_key: 1cf2ebeb9752756c
  stem: gait_m0_70
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 3810.904597498354
    torque: 3680.2398560055485
    posture: 130.66474149280546
  solve_time_s: 5.874295294001058
  iterations: 39
  sha256:
    gait_m0_70.yaml: 4129333a819f6e85b8ec1bb620fe4f0262e7228affec18c57ae23d276d8e98fe
    gait_m0_70.npz: be7b3b16e4c5609c7618dc06103d2edb2566099cd9e031092e0962436101c2fc
    gait_m0_70_fit.npz: ab43f5fbc0392cd3720d80e0699777ea066a4829ba55e2c5554e596840f069e4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.7
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17988
- speed_mps: -0.6
  problem_key: 3ba43f9d1b6c6f31
  stem: gait_m0_60
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.50 m/s
  cost:
    total: 3757.3075120923777
    torque: 3627.990135637604
    posture: 129.3173764547739
  solve_time_s: 5.122534328998881
  iterations: 33
  sha256:
    gait_m0_60.yaml: fd64f0fe8b791b42f8a71baeda086746e1a5b42710a3247339c081df0d74b184
    gait_m0_60.npz: 68cbeacbe69017d75a2a5bfba8a5e0f49809fccf9bb5109d4b8b7652610e730a
    gait_m0_60_fit.npz: d68d98f5148bde2fa06d1939c1428a55117f1e52449357c4315542281e2d5cde
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17988
- speed_mps: -0.5
  problem_key: 2dbba3e05aaa259e
  stem: gait_m0_50
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 3714.8393552032503
    torque: 3588.4124576482322
    posture: 126.42689755501817
  solve_time_s: 4.290728225998464
  iterations: 30
  sha256:
    gait_m0_50.yaml: 8fa06af53057509c53787a4ce32d8d375d2f67248e6e54f639db3a89c54442e5
    gait_m0_50.npz: 98ecedebc29a5ba248d9262cec426b5474695cc04fb471265b31958bdb3c2af0
    gait_m0_50_fit.npz: f7695bde23a3e9e7a4c8971f8c6fbbee8c84bbd3abd77927d47e35583fbea619
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.5
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17988
- speed_mps: -0.4
  problem_key: 6ebac8f590624dfd
  stem: gait_m0_40
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.30 m/s
  cost:
    total: 3683.9886643009686
    torque: 3563.33936373241
    posture: 120.64930056855825
  solve_time_s: 3.5811055840022163
  iterations: 27
  sha256:
    gait_m0_40.yaml: 0b58d060273853e096a8cfbf559dff20c446d464471c81878de740c0472b6d44
    gait_m0_40.npz: 879536d04a66ea69e933ed1a617c70be86945ac95ba97a0c1b2700f48061d7c0
    gait_m0_40_fit.npz: dcb27a2fc8ce336812b8820143b26607493282c61391cf37d8d9909bb5ced8b3
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17988
- speed_mps: -0.3
  problem_key: 59773ec64f475685
  stem: gait_m0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 3670.4127869039935
    torque: 3572.6358501908812
    posture: 97.77693671311219
  solve_time_s: 2.368447726999875
  iterations: 16
  sha256:
    gait_m0_30.yaml: ad0827054ad02e9236029cb77c67c95181bbe42f2ba1d372d2ab4ea140c8a989
    gait_m0_30.npz: ac99d024555397c7e03456a21e1460e07c8d0b9058d9d48813cb17209aef3956
    gait_m0_30_fit.npz: 472a652cecbe43fdec8684b556f35c45cc27aef1c6e7412fdf33c2e3e3093ce4
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.3
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17988
- speed_mps: -0.2
  problem_key: 1f9d2f414622f253
  stem: gait_m0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from -0.10 m/s
  cost:
    total: 3676.5507872397984
    torque: 3595.8074397021132
    posture: 80.74334753768512
  solve_time_s: 1.7873624999992899
  iterations: 13
  sha256:
    gait_m0_20.yaml: 0a4b86fb86936d502cf2929828416c7505ebf33e33e2eba62f2ccc9434247f78
    gait_m0_20.npz: 48d8f028190c458bd5e239e42e1cdba07aa512e6e2e76d87f6649cb2642dd208
    gait_m0_20_fit.npz: 58fe4cd366c9e75012598ee3cb3437ba718567712c1f509a8c64ead00837288f
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17988
- speed_mps: -0.1
  problem_key: 52a377e271e7c0b3
  stem: gait_m0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3685.851749544754
    torque: 3613.2259235307006
    posture: 72.6258260140534
  solve_time_s: 1.7142292499993346
  iterations: 12
  sha256:
    gait_m0_10.yaml: 1de326ded9b587376312f275d4b5887dc9f4854a5b92ace7639c311fc600d2f9
    gait_m0_10.npz: 1f28f09e0c049102725ac6b8e035a2c2d53064c46daf37a4efd42e6c8c2cbd56
    gait_m0_10_fit.npz: 95ae2b4b22ab372b000614b9694ab575f1911a2c699590954637243ac1d058b0
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: -0.1
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17988
- speed_mps: 0.0
  problem_key: 994eae0e718ba51d
  stem: gait_p0_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: cold
  cost:
    total: 3694.350870240282
    torque: 3624.0710457531954
    posture: 70.2798244870864
  solve_time_s: 10.733157745002245
  iterations: 96
  sha256:
    gait_p0_00.yaml: c398a76641131c4899087c43268cf6ea9c1eefcb1eb134d92f1a71c468116627
    gait_p0_00.npz: e8278ad8aba550d1583224c6c7375739eaa9058e9417be653880269d3598a6e8
    gait_p0_00_fit.npz: ceb10089869c9278ca26f934bb6b80b41ce87a115e85e712156e6cdc209fd7ce
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.0
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17985
- speed_mps: 0.1
  problem_key: 7fbcd6d0094046ef
  stem: gait_p0_10
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3701.301592803431
    torque: 3628.2435869510605
    posture: 73.0580058523704
  solve_time_s: 2.3488069140003063
  iterations: 17
  sha256:
    gait_p0_10.yaml: da27caa5319b360d5fc0859210e61d3576329bff7c6129542e6d2c17b71e3044
    gait_p0_10.npz: 5d1db71bda99b8315c5503864b0c80a59a1abc162bb9c39f42f9360be96cb9f4
    gait_p0_10_fit.npz: e7ccf5a1f4332d0d7779084087693b90c057e7de9a1d4e5a473143aebc5396f5
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.1
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17985
- speed_mps: 0.2
  problem_key: a863950227412ac6
  stem: gait_p0_20
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.10 m/s
  cost:
    total: 3707.079531097497
    torque: 3626.3744349122394
    posture: 80.7050961852572
  solve_time_s: 1.8183135540020885
  iterations: 12
  sha256:
    gait_p0_20.yaml: 7351381515a05c2c834d27b1a75586ab694383ed30cc12b4539ba541d905e0dc
    gait_p0_20.npz: 4ccff8f5f42fab153a62028a18d7731f9aa739804e1480223918b1bcffb059a1
    gait_p0_20_fit.npz: afc46a92e179f1bb7a863d67893dd9ed9579af74c217f5b5d2f2b57e0c8b0582
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.2
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17985
- speed_mps: 0.3
  problem_key: a74cb67b6255af3b
  stem: gait_p0_30
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 3715.9295788647955
    torque: 3619.1890269543314
    posture: 96.74055191046394
  solve_time_s: 2.0583703789961874
  iterations: 13
  sha256:
    gait_p0_30.yaml: efc2553911af6c8995f199af96e69c16da10b6a66a258a0e637b74b2a9277b58
    gait_p0_30.npz: 72018c48a8f00a86d5235d28bf274fa6effab1c584db5d75066c59d87aeed673
    gait_p0_30_fit.npz: fedb40bea46d6f989738d56768b1914aa89ccd7489692c74f974a54e7c09bcd9
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.3
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17985
- speed_mps: 0.4
  problem_key: b52968d9c5d1b36e
  stem: gait_p0_40
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.30 m/s
  cost:
    total: 3744.881200021007
    torque: 3626.315473793132
    posture: 118.56572622787496
  solve_time_s: 1.950294253998436
  iterations: 13
  sha256:
    gait_p0_40.yaml: caa962f27e01a21ae2873bd6df696fb4aef0be91def08fcdd66d185643f0cd3d
    gait_p0_40.npz: 48a85d631584f452bf20fa3052396613662810f5163f70084c34578c35745b28
    gait_p0_40_fit.npz: 84e3338fead1a0bec4ac58584eb7453321440a2c6905de88601cd47be2ddf6eb
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.4
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17985
- speed_mps: 0.5
  problem_key: 9409d764de452f03
  stem: gait_p0_50
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 3791.1763397807713
    torque: 3667.9748314076646
    posture: 123.20150837310666
  solve_time_s: 2.3088426789981895
  iterations: 13
  sha256:
    gait_p0_50.yaml: afa3a2c775cc2f17567c9a807e3f442c3bccba8d7aed30008bf6c0f1f54a83f8
    gait_p0_50.npz: 2a5b0fba5e49c3ce4e53edbc8ab2afea7838cbe8bb577b560ee536ddc487d1e6
    gait_p0_50_fit.npz: 03f118860a0cb6e07c243964a300be2dc95a9f4c049c25615bf285fdf0d5da6e
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.5
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17985
- speed_mps: 0.6
  problem_key: b95a1bd285796025
  stem: gait_p0_60
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.50 m/s
  cost:
    total: 3849.6904674043094
    torque: 3723.675669449265
    posture: 126.01479795504416
  solve_time_s: 2.06612141700316
  iterations: 12
  sha256:
    gait_p0_60.yaml: 998ccd3d606df7f61e4f6e4c546d83f79608952a3645385996b6d18d20a9c32e
    gait_p0_60.npz: c442888152d3b1159fe9385763cecfc3e875a9f000d1ec935134ada6a0c08162
    gait_p0_60_fit.npz: b61b93c4f52babe45786d74ce15d145ea299de3857824353021fbe6dd1bef36c
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.6
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17985
- speed_mps: 0.7
  problem_key: ad7da888db81f3da
  stem: gait_p0_70
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 3920.001145472897
    torque: 3791.9337303463026
    posture: 128.0674151265943
  solve_time_s: 1.8471980789981899
  iterations: 11
  sha256:
    gait_p0_70.yaml: e0e2f0ae18926c8b44691fb4e2b26411b148a6251b73d559e1c8b36138b5f9d0
    gait_p0_70.npz: 3c7d920bedc0d6a6c164c88fcda3680800bf5ef8726e13e03a233b1dc03e5b86
    gait_p0_70_fit.npz: b463d6706c33767afffc30d9da9839b3a1334ba19c40d00731f10458ab6132c8
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.7
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17985
- speed_mps: 0.8
  problem_key: 19ee585bfc30a3a6
  stem: gait_p0_80
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.70 m/s
  cost:
    total: 4000.1972790094005
    torque: 3870.2935798805115
    posture: 129.9036991288888
  solve_time_s: 1.683925557998009
  iterations: 10
  sha256:
    gait_p0_80.yaml: af4f95c55d84f2e021b0286cd836d846198e53c8e0c30fde48c9e073a623cfd4
    gait_p0_80.npz: d0b578d700eedca1d3a1de6beb565aa2b6732cc378a4b724fdab888ecfb136ab
    gait_p0_80_fit.npz: 7a5a0a556b0b2f3d0aee6f95153231cee936487c5dcd60faa0d74377907bf311
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.8
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17985
- speed_mps: 0.9
  problem_key: d827aa8082732226
  stem: gait_p0_90
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 4090.1118665033196
    torque: 3958.367773431542
    posture: 131.74409307177774
  solve_time_s: 1.9208859479986131
  iterations: 11
  sha256:
    gait_p0_90.yaml: 6ac4cf83fc735018e5bda38158d006039f58ed074106a0ef768de332542ca3c1
    gait_p0_90.npz: a9a7054b63d353d56f8748dcc0ed2f977ffde578e15bb30a58619d9c6b0d028b
    gait_p0_90_fit.npz: 93f50b08ce96e06ddc1bc263b4355035042c0d0cc290f84f92c782483bfaf231
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 0.9
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17985
- speed_mps: 1.0
  problem_key: 8638e9adca587211
  stem: gait_p1_00
  status: solved
  solver_status: Algorithm terminated successfully at a locally optimal point, satisfying
    the convergence tolerances (can be specified by options). (IPOPT status 0, exact
    Hessian)
  initial_guess: warm from +0.90 m/s
  cost:
    total: 4189.849997933843
    torque: 4055.970644806556
    posture: 133.87935312728698
  solve_time_s: 1.7354001469939249
  iterations: 12
  sha256:
    gait_p1_00.yaml: 25750a9b8231529a354e6ebf21573645fdf46bb08d5a71ecf46f24067506f023
    gait_p1_00.npz: b2f17f6952135165d032950dea24974b5217a2841e43c89e488cbd0b90b46ad8
    gait_p1_00_fit.npz: 31c7e5915996359ef59ef54c8463a703bab74bd560c82e73d7dfca3dc8221690
  fit_config:
    degree: 5
    num_samples: 101
  grid:
    speed_mps: 1.0
    lateral_speed_mps: 0.0
    step_height_m: 0.0
  worker: vm:17985
