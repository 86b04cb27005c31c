format_version: 1
entries:
- speed_mps: -1.0
  problem_key: 7848d8e89f779d56
  stem: gait_m1_00
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from -0.90 m/s
  cost:
    total: 4221.504114508213
    torque: 4080.5329494251905
    posture: 140.9711650830225
  solve_time_s: 752.2048027889996
  iterations: 2140
  sha256:
    gait_m1_00.yaml: ac9f50d65137788bd9b1e739a793b960bd27f73f5ba7733d04943cad3179a742
    gait_m1_00.npz: aa5d9d5abb65393b01383bf18c143f99e7421a6d51df5fd39a47605fa800b78d
    gait_m1_00_fit.npz: cf1553ab071be74e4ef5d4ae328c8147d9391af542150c78644eb32ec9f482b8
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.9
  problem_key: 4319968a42c5ba28
  stem: gait_m0_90
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from -0.80 m/s
  cost:
    total: 4084.647965962651
    torque: 3946.7130236387834
    posture: 137.93494232386797
  solve_time_s: 237.6128783889999
  iterations: 710
  sha256:
    gait_m0_90.yaml: b2c9f7c2e387670263dbba813cb62f4c7a465a5b934ce5baee046883029acf36
    gait_m0_90.npz: c5e7844f6e6459539d2c730d58aab2486a2823003f62630801b24e8e5d192d51
    gait_m0_90_fit.npz: 55dafaf9edb4abab88a313f4d8f46695fe5d9a343de2547ab3e059324256c11a
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.8
  problem_key: d2999d8ca013f71b
  stem: gait_m0_80
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from -0.70 m/s
  cost:
    total: 4136.322559807743
    torque: 3985.5630118225895
    posture: 150.7595479851536
  solve_time_s: 157.70270527899993
  iterations: 336
  sha256:
    gait_m0_80.yaml: 770ec1460f8e902247a901259067dd18523bb11e60f0111a7a8af7850de2a784
    gait_m0_80.npz: d0dc950f47ce842c6aae9858b6b9d8a47d23d2462b83b28c29be94b03a43ec96
    gait_m0_80_fit.npz: c0bfb263010e185ef7fe94ec7668ca2ea0649ce79cdc30de98f06ccea6630bea
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.7
  problem_key: b0bad43f04b3edaa
  stem: gait_m0_70
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from -0.60 m/s
  cost:
    total: 3822.417333250361
    torque: 3705.03025518078
    posture: 117.38707806958092
  solve_time_s: 320.5470189759999
  iterations: 907
  sha256:
    gait_m0_70.yaml: 53ef74123bff959a4b955a248ecf302fb0dbb0a203c766da9ad09fc553a95726
    gait_m0_70.npz: 355134c7ef5e72e9785a565a44387e2249c91db3240d6c1af3b1a5cb181d2fd6
    gait_m0_70_fit.npz: 4272c5d31c87c23406f1a7589e9eef134cf02a19e58d4899f67f0fe7a1565e4a
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.6
  problem_key: 9b6bd3a98d08111f
  stem: gait_m0_60
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from -0.50 m/s
  cost:
    total: 4249.878655039718
    torque: 4054.961462671267
    posture: 194.91719236845083
  solve_time_s: 34.82311699599995
  iterations: 97
  sha256:
    gait_m0_60.yaml: 692222762a0a813c38f5f4dc62280511b6c61e7f0254481e4415c8a32ec707ce
    gait_m0_60.npz: 7bda85a1e87f7c55864a2149a91896fab67be31b2d998b542e70977fcba988da
    gait_m0_60_fit.npz: af047681feca2754d27b09a321f42e1acd198cab05ce5e3638365ff142167783
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.5
  problem_key: bfa6cfc20c3e78d0
  stem: gait_m0_50
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from -0.40 m/s
  cost:
    total: 3890.970439248471
    torque: 3768.8120647380215
    posture: 122.15837451044945
  solve_time_s: 268.1392548570002
  iterations: 738
  sha256:
    gait_m0_50.yaml: c87ee7d183f0ec12dbd264901d27ca10c0b54f1b844910ed98c2ebda9dd99931
    gait_m0_50.npz: fa290c437ca05c82cfff9823a5c977025d620a119a3714a262a82c17875779ed
    gait_m0_50_fit.npz: 6778284e303dc4b703759b2c27e87a0df0e0fe7988046c095227e94d5cd349c7
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.4
  problem_key: 49d3cd2e6488ced0
  stem: gait_m0_40
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from -0.30 m/s
  cost:
    total: 3661.2004773512863
    torque: 3559.528415427997
    posture: 101.6720619232894
  solve_time_s: 236.26110081799925
  iterations: 484
  sha256:
    gait_m0_40.yaml: 41844be86f11c6fd47048e238f4ea2c89733ef4fccbfb668fde64a8be2a89249
    gait_m0_40.npz: f8e749992166b536edeb84cc2e7ccb1d432a1ea309f1f4f9134e15f1b40288bc
    gait_m0_40_fit.npz: 7cbd684839dcc8bf4798a3ef8541a526009441834b73ca6e41d25fa4cfa7e8db
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.3
  problem_key: 259b541401e8bd95
  stem: gait_m0_30
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from -0.20 m/s
  cost:
    total: 3626.573474635403
    torque: 3530.296473395898
    posture: 96.27700123950484
  solve_time_s: 736.0831635229988
  iterations: 1458
  sha256:
    gait_m0_30.yaml: 9097f920e11e03a30b86e9e524d847c414d49c64080c8d8c0a0e90b785cb65d4
    gait_m0_30.npz: a5c783d286cec1a2143154185df4ec5c4e6867daa70945e07b92e7e55e9b9ac5
    gait_m0_30_fit.npz: 9a56a2a6433aa293b5ea5ec5fc0c0539b9b664eb79983babccf52c3cc23e80b2
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.2
  problem_key: 5e6cb9923a073690
  stem: gait_m0_20
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from -0.10 m/s
  cost:
    total: 3536.462602012832
    torque: 3450.1728550916873
    posture: 86.28974692114481
  solve_time_s: 249.96181534399875
  iterations: 493
  sha256:
    gait_m0_20.yaml: 777281296426318f66768e5f2795ea70a5543ab985a9965b80b95054cd9eec6f
    gait_m0_20.npz: eff00e642aa22fc40ea90eb1484d35dc22884615478fb529058225af2aeb9583
    gait_m0_20_fit.npz: f9ef6f94506e1a6dcbe9d829238d23d8b951bbf9c529945b3a5b6513c281cafe
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.1
  problem_key: 544058d65e1af2c4
  stem: gait_m0_10
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 3534.427753863392
    torque: 3459.396025745219
    posture: 75.03172811817274
  solve_time_s: 58.565274386000965
  iterations: 108
  sha256:
    gait_m0_10.yaml: 1d7e735355a289e04294717496cc1424bfebc4ed34e5c7a5434ffdc4de5bfaf0
    gait_m0_10.npz: 07be2e4040a8859d6ea4ae65b872f8913ac2f6f4f8b9f7139d26cb3d68a4f7f8
    gait_m0_10_fit.npz: d4e9b2bd474d27265ae126021f1389e7c9877de9f57cfe81dcb98b1cd2d65d71
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.0
  problem_key: 823aa8897aa18725
  stem: gait_p0_00
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3534.86268331303
    torque: 3460.7948482806405
    posture: 74.06783503238954
  solve_time_s: 310.3104911039991
  iterations: 474
  sha256:
    gait_p0_00.yaml: 9e08aaeff2446aa7d39d79f841f80d734fe672d21ca6904624e3fe618aff9ef6
    gait_p0_00.npz: 5219e1a7fa797549dfdab13f6773b1e13fabcd883613225cd148696aeef3d761
    gait_p0_00_fit.npz: b636171b3c020029a361a256414a52579b7eaedc052f297e9783f0b096521ae5
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.1
  problem_key: c8ea57640aa46cad
  stem: gait_p0_10
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from +0.00 m/s
  cost:
    total: 4518.896245841404
    torque: 4368.728113518871
    posture: 150.16813232253304
  solve_time_s: 23.20266062399969
  iterations: 62
  sha256:
    gait_p0_10.yaml: e2dbf9d1596f4cde0844db738f182c7b7e10a33abef7b05294c4a98f1a128228
    gait_p0_10.npz: f32befbac62ab3927488bf447233eccc31a2775f4acba095d630bfc3eed7bb75
    gait_p0_10_fit.npz: 296f2a20145869ceb99a60afcdf98b3eafb926c0186f00ff4c76df07eea52c5f
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.2
  problem_key: 11965a72051b1191
  stem: gait_p0_20
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from +0.10 m/s
  cost:
    total: 3750.096839533069
    torque: 3662.40295174447
    posture: 87.69388778859914
  solve_time_s: 259.9217768010003
  iterations: 560
  sha256:
    gait_p0_20.yaml: af51b302dc8493eae25c67775da1a49483d8b97442c9963fdc5ae2d4ebc36005
    gait_p0_20.npz: e906a822f5de38a428ac9d65c0a64e6c57f13a0f661321aaf312f1c133c1c390
    gait_p0_20_fit.npz: 27683085f434dcd2401c41b8d87fa5fca2e67a54bea2ad85a5c95cba073b1a22
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.3
  problem_key: e239f4470dc7e964
  stem: gait_p0_30
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from +0.20 m/s
  cost:
    total: 3724.405338031259
    torque: 3632.130610179753
    posture: 92.27472785150567
  solve_time_s: 287.098138940999
  iterations: 803
  sha256:
    gait_p0_30.yaml: 7f381031a86fb6057960ea8473b2b35ddc2bc0c9951ff2fd23b60a93cff8c493
    gait_p0_30.npz: 78e185515387143b185e39ddbbd9a3f6f7467602fe6507b113160cdce2403c31
    gait_p0_30_fit.npz: c3e37c9a9f67d261a40cf762c7091b0231b3a6de1c89d810cf4f6743a799de9c
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.4
  problem_key: da680eeeca9756ce
  stem: gait_p0_40
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from +0.30 m/s
  cost:
    total: 3741.053055012475
    torque: 3642.3595324488374
    posture: 98.69352256363736
  solve_time_s: 702.1647869049993
  iterations: 1911
  sha256:
    gait_p0_40.yaml: 55d08359b9c847c811d92afbb646a0acec9248d5ce93cecbb4c9625071d634ff
    gait_p0_40.npz: 029d371bac7944d177f0f5377703dd52fe0fcd8b67494e6ba380d694bc7f15d8
    gait_p0_40_fit.npz: bb7c212314d6c40e5955fb73413a7295b0c08c12057032ddbb60c05b8ef00282
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.5
  problem_key: dcea95f4f5e97c16
  stem: gait_p0_50
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from +0.40 m/s
  cost:
    total: 3810.5184422813995
    torque: 3688.1910291610848
    posture: 122.32741312031474
  solve_time_s: 138.31722675499987
  iterations: 367
  sha256:
    gait_p0_50.yaml: c1694fbd6b9404703d6e624bbdc2d53a45192bc034cac46b71b1e228cf01a5b6
    gait_p0_50.npz: 64ea7ae28ff51b177c1e5e38ef10b13a79832a0880942adcce4bef14b2449fd7
    gait_p0_50_fit.npz: d3cd9a65d4ceb7616b022a1475ba06fca6faa79667b54714f3a208a291c1f0b3
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.6
  problem_key: c83696952731fbe6
  stem: gait_p0_60
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from +0.50 m/s (failed), then cold
  cost:
    total: 3649.3348513738497
    torque: 3529.126457098689
    posture: 120.2083942751607
  solve_time_s: 148.5528956900016
  iterations: 509
  sha256:
    gait_p0_60.yaml: b38363ffe9c1152ddd4fd4ec692b01fefa24eca0a2a7d4409142ebabf3afdee1
    gait_p0_60.npz: 22167bc4355404ba6ca3aaa65f29559c06d2e539347a268bd5aa378d7f0ef8e9
    gait_p0_60_fit.npz: 64bfa564933e96303e2a5625ff9744b049c4b1428c9187836bd2467a0160784a
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.7
  problem_key: 6717fa38c1147071
  stem: gait_p0_70
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from +0.60 m/s
  cost:
    total: 4170.838178052214
    torque: 4030.7094738825845
    posture: 140.12870416962934
  solve_time_s: 81.77529777199925
  iterations: 257
  sha256:
    gait_p0_70.yaml: 1c8dfa363720b5c87bb405aa1ff9bc0ed0a77be5347c33775ffce9900109eb59
    gait_p0_70.npz: 56921561e6f446d960114a1bfa88cddb18edfc6918c6e09b15d57c0746d2e4a6
    gait_p0_70_fit.npz: bcf838f84f38457e9453ff518d646e0c451813be9e359437a4bf80fae8c50cba
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.8
  problem_key: 39d195bcaaee0b1a
  stem: gait_p0_80
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from +0.70 m/s
  cost:
    total: 4085.1971403979524
    torque: 3951.9237156385957
    posture: 133.27342475935646
  solve_time_s: 391.69331606099877
  iterations: 1174
  sha256:
    gait_p0_80.yaml: 8503c1642449bf3f488978ac362f1c6b66dc72166498d833d437fae07bfbf33a
    gait_p0_80.npz: dd83783ca429f41fa966867c9af79fced08151f5cd1e1d8ec121c93159f37d2a
    gait_p0_80_fit.npz: da1a315a25eacc38e3f82d06a21bb355a8f72cb51857520437c87973c0742046
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.9
  problem_key: 37878e5e68048d53
  stem: gait_p0_90
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: warm from +0.80 m/s
  cost:
    total: 4031.5894962613925
    torque: 3903.927235199583
    posture: 127.66226106180962
  solve_time_s: 212.54556756500097
  iterations: 627
  sha256:
    gait_p0_90.yaml: e360208d03976f00315366a85805952ca970f2e3e144409afb650ea10935f479
    gait_p0_90.npz: acda332d86f1d306831b696c7c9a9d7d50f1629ed9c62049b142702057b33cf1
    gait_p0_90_fit.npz: 1cbd9ce9c66f4d9ba18877d4355871bcd11713fb5dfa1ee411415fd5afd709cb
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 1.0
  problem_key: 19340bb6c0bc0223
  stem: gait_p1_00
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3986.1600954070896
    torque: 3862.773188940013
    posture: 123.38690646707651
  solve_time_s: 270.4838942289989
  iterations: 558
  sha256:
    gait_p1_00.yaml: 43ce5dca481340782dddb11280a75152e0dc044935e9265106cfb64a056b4627
    gait_p1_00.npz: 8d03890931bd066753993ee11627cbcdf31a39b032e837e9b6b9c64f6f8f15c4
    gait_p1_00_fit.npz: 8476c69e3ed8de89dd02b386c1c1900c489ac39da81461c4c061d67bd6430cf4
  fit_config:
    degree: 5
    num_samples: 101
