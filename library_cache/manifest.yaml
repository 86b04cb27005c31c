format_version: 1
entries:
- speed_mps: -1.0
  problem_key: 0464916d3bdc09e5
  stem: gait_m1_00
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3945.3355818283285
    torque: 3817.3427675267753
    posture: 127.99281430155295
  solve_time_s: 94.76234424100039
  iterations: 243
  sha256:
    gait_m1_00.yaml: a81575c4bf128c8c6c3b2c831cf056bdba6312292a636fd236d2130d29cf9157
    gait_m1_00.npz: f7c41205af3433017df23505127361126c10c19016889b5358f00b0b5d3dc2ad
    gait_m1_00_fit.npz: 4208482548a29cbeb2c4688dd6ad67dc57b4527a63224d7710a91123df007109
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.9
  problem_key: e43ee3481099cbdc
  stem: gait_m0_90
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3844.6523734656234
    torque: 3718.639720197715
    posture: 126.01265326790814
  solve_time_s: 115.21147591599947
  iterations: 326
  sha256:
    gait_m0_90.yaml: 09b6511a5e98d52deeb6be20f27949b9094e18e5d5d9679251b327fbbc4f2d72
    gait_m0_90.npz: 3e765cb27205a1110eaa228d6183db4a0404783effa0acefbb54efdf130fcc5a
    gait_m0_90_fit.npz: c021319791cef61dea45ee6808dad3dff1cf6f200f942ef63cce5f66c05a743e
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.8
  problem_key: 144a1504dcb6743f
  stem: gait_m0_80
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3781.217670247198
    torque: 3651.2115912379463
    posture: 130.00607900925158
  solve_time_s: 91.29417222200209
  iterations: 272
  sha256:
    gait_m0_80.yaml: 2da2698f5fc669b0f7c6be14212209db47f93a09303443e5329038d43d1baaf5
    gait_m0_80.npz: 15e766e38364d4c6eccf286e5f1843abc1440fd73bba8f1dfcbaa3aac67ed103
    gait_m0_80_fit.npz: 105b16850ff3b21a716591484487b40f78a34e177e83977a03f32f612bf0736f
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.7
  problem_key: 8b5d0a9481a1414b
  stem: gait_m0_70
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3709.7257883476814
    torque: 3581.500790972147
    posture: 128.2249973755343
  solve_time_s: 82.9298812119996
  iterations: 233
  sha256:
    gait_m0_70.yaml: ca66c64a584e19f02f8f25b159f090942f434185504bc72f38df65a609655ef2
    gait_m0_70.npz: cc9cc77e56ecddd3e231ab53006182e393e6332ffb3f7c8241882887bf6db66a
    gait_m0_70_fit.npz: 0f0e208cda7f06067dad23408dc7896c34af527855236143998324e77785e984
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.6
  problem_key: 673a5a72ad6a9365
  stem: gait_m0_60
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3815.5939086922335
    torque: 3685.7431461850147
    posture: 129.8507625072191
  solve_time_s: 40.58434801900148
  iterations: 120
  sha256:
    gait_m0_60.yaml: 57bfb06958eef3ad7b93114b7559abc63a4e33db0ec31d939cce6c22ca957c9b
    gait_m0_60.npz: 1dc7aada08f15811f33d46a26482ccf3aa63ff22d9ad7c32041d4c2569d9f742
    gait_m0_60_fit.npz: b9749d9e94637dc291a8f35ff93a8042430c2d75199b02fa2211cca49adea1a5
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.5
  problem_key: 418122dfe502ff3e
  stem: gait_m0_50
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3606.1391116463456
    torque: 3485.438128121153
    posture: 120.70098352519229
  solve_time_s: 81.95208599299804
  iterations: 273
  sha256:
    gait_m0_50.yaml: 96d33508548f103aef448cda87fc715ec301524bf0004f42a6b676070cc5e169
    gait_m0_50.npz: 98d746c65a9672e3031c86286903d86f934c3f9040a57556a8ae9ca23beebc50
    gait_m0_50_fit.npz: 6d6685dc17c8d0f2aa42f306103b12ae31bfa451bf4d00bd488b5ecfd582ba5d
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.4
  problem_key: c1187a4697b8087a
  stem: gait_m0_40
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3607.152692254397
    torque: 3506.583175793367
    posture: 100.56951646103015
  solve_time_s: 55.05627639999875
  iterations: 156
  sha256:
    gait_m0_40.yaml: 72692ab4873e89a2921b363d0c01e1c2cc545018a9e56712580e06b9df419822
    gait_m0_40.npz: b65fe68554ad5ca114bef6790ea3f4d37c3a49bbd7c034d2c6450b56342f0be4
    gait_m0_40_fit.npz: a14dca3008bb510fb7fb4a758bd27d820a7a76bba5f6f03afada0cde5e24fdab
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.3
  problem_key: f53d47ce24ac40da
  stem: gait_m0_30
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3567.043395955704
    torque: 3470.3796387060424
    posture: 96.66375724966177
  solve_time_s: 79.47871144100282
  iterations: 216
  sha256:
    gait_m0_30.yaml: 09fa7f595a98abb8661f3d39705d31c181826414960731e0b186b13f79fde9c0
    gait_m0_30.npz: aad8fcf84d8de82eb8b994472d5f94902cb6c708f348c7b6b7de3ca85c89c7ce
    gait_m0_30_fit.npz: e30c2cb3a9f6898959429065bc3d63c9a5a6bf78b14e0c0d13c6485264484a75
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.2
  problem_key: 2bc58690cb00a1d6
  stem: gait_m0_20
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3552.8391083468027
    torque: 3466.474024291438
    posture: 86.36508405536445
  solve_time_s: 46.532115001999045
  iterations: 145
  sha256:
    gait_m0_20.yaml: cd7443bc864d6102a6eaca8f68b09b96379dea2587a489e2a4abf139539651e0
    gait_m0_20.npz: 8f8534dd54919ece930c69bc895846299478cfb489c31a4d62417fd152a1a0c1
    gait_m0_20_fit.npz: d1d17e02d0f09aaab731a0fb172025725e667d79cdf3dd8be30ef0fcc5aaa037
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: -0.1
  problem_key: 112bffdb5d6f8b62
  stem: gait_m0_10
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3564.846449347912
    torque: 3490.3730431959702
    posture: 74.47340615194162
  solve_time_s: 405.43609949200254
  iterations: 890
  sha256:
    gait_m0_10.yaml: 3e9b40b3c1aa294f71e508ad7eb8c09add4adddd32c976bf100bae43656956ba
    gait_m0_10.npz: b9535c29f9ee9a731b067299b4f4f1a7c58849673a20f015a6dbb54aaa6b4867
    gait_m0_10_fit.npz: 7efece523610dc116f5b01904d79f3f99e0a6872a5282a9bd3fabfbbfe64b08b
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.0
  problem_key: d372f35e6cad1f27
  stem: gait_p0_00
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3572.1594176423687
    torque: 3497.814629929969
    posture: 74.34478771239948
  solve_time_s: 62.65707868299796
  iterations: 163
  sha256:
    gait_p0_00.yaml: 069b59ec658722334808f249e9d6b7d848c8a1a4f13b7bb327aadf9ce652d089
    gait_p0_00.npz: 9471ba95a40749692c9cda4dd5fb1eb7d98e5bac12166a32929bac2afb750ae5
    gait_p0_00_fit.npz: 57f6eee8a78adf4ab886766e38dbfe3800e88197d58a98c8901d73c64304afe4
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.1
  problem_key: 26eb07248c91e7c6
  stem: gait_p0_10
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3547.8681034922915
    torque: 3472.2199653078915
    posture: 75.64813818439991
  solve_time_s: 296.282350614998
  iterations: 587
  sha256:
    gait_p0_10.yaml: e4f33c42db2318ee03a523457dd2579bee7c8a717f4172ac2eab62a970c4acd4
    gait_p0_10.npz: 615a80765aa5ce070b16e3d007b985d482b702006214f41082c67bca5121b6cd
    gait_p0_10_fit.npz: 834559b64c0950444047c7df3416b36540456604e5ca1506e74af921f4c78ac9
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.2
  problem_key: 47da4e0b4b654891
  stem: gait_p0_20
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3556.389328160528
    torque: 3471.8561408538617
    posture: 84.5331873066663
  solve_time_s: 220.66274961300223
  iterations: 632
  sha256:
    gait_p0_20.yaml: 9d849f88b0edc78186d907e7033a67fdc92b97d05f07510e923eb21efa32cffa
    gait_p0_20.npz: f0fd5a2bfcda2a539d9d12e8eb318d7de0a37ca4422a07d9fb7db4da1509c27e
    gait_p0_20_fit.npz: 05aa7e5d35d37e93fc05883ae267a7d6438e740cedf3f8f16957097bfaf70022
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.3
  problem_key: f39b72a94b70e340
  stem: gait_p0_30
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3566.29552218069
    torque: 3472.589216945449
    posture: 93.70630523524103
  solve_time_s: 73.90592568899956
  iterations: 246
  sha256:
    gait_p0_30.yaml: 386157783fd37f2c94c4fecbee174f8a99b6daf159d1e2d9db01d256429695fd
    gait_p0_30.npz: 9db41cdde47f1dc96cdc72989efcfeea9b6512b38c13de703bbd166d36927e26
    gait_p0_30_fit.npz: 1fc42f7290fca1756595f18bff972a82abc8ac8160cf62a59da21905ed74d7a3
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.4
  problem_key: a39b24e2dde4b4e7
  stem: gait_p0_40
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3573.7848649264006
    torque: 3457.327623049905
    posture: 116.45724187649556
  solve_time_s: 65.20603312300227
  iterations: 208
  sha256:
    gait_p0_40.yaml: 9072cd6fde7fd8171742bb7d8d1966148e9eb6e24d231d5e1e688143ea51ae73
    gait_p0_40.npz: 9f51469c93712c58e93a9a62dce08b2f85340fbde77233fa34a3e7200ca73935
    gait_p0_40_fit.npz: e148f6591d2d18e1e02a9ad154d4043cb90dbcd1dc1870089ef308be9f281e6d
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.5
  problem_key: 572085a87534947a
  stem: gait_p0_50
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3609.9355146131497
    torque: 3492.919145622769
    posture: 117.01636899038057
  solve_time_s: 56.10784931100352
  iterations: 161
  sha256:
    gait_p0_50.yaml: f747f0ccfcc311e22a8a70992e67e44fa6f0d614238cde064efe661ea324e668
    gait_p0_50.npz: 068f06af2a2731fe009067567128d403cfaf9e50526cad20273ebcde6d23fe47
    gait_p0_50_fit.npz: 054903771c220d705f943de7bd546840361722d72f22cdf7e7d7f6d91efad33a
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.6
  problem_key: 4f881ceaa654168f
  stem: gait_p0_60
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3652.203582348362
    torque: 3529.4799030200816
    posture: 122.72367932828062
  solve_time_s: 147.6188586649987
  iterations: 459
  sha256:
    gait_p0_60.yaml: 34f515853ecb7d7651321e9dd92b938ee0e9ba3063fc54cf30aca272472f0ddb
    gait_p0_60.npz: 7a453583c1dfa6e47e9ca873fb9fafdc220765a4978be6eb65e1a25d323219a0
    gait_p0_60_fit.npz: 4e777f3fdac6990d87800435cfd659c0030269470fa5661e7a558a86f2ac1006
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.7
  problem_key: 8aae1bc87a118769
  stem: gait_p0_70
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3718.164741037893
    torque: 3595.863270705403
    posture: 122.30147033248964
  solve_time_s: 136.79405138199945
  iterations: 373
  sha256:
    gait_p0_70.yaml: 0d866c34dc7ce5ba4fd027216f8a5b266e356f415327119c8421f02e2aaaa6af
    gait_p0_70.npz: 6dbb828ca74de235c49298f0764a33c5781233e2d0acff4f2deab95909376c26
    gait_p0_70_fit.npz: 8cfb1debf3ff7b635e539c3afc04d75a3e74efa6445840e8bdd3741d62958042
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.8
  problem_key: c867f99d4dcb466a
  stem: gait_p0_80
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3798.823432131236
    torque: 3674.9901834641037
    posture: 123.83324866713225
  solve_time_s: 166.72641120900153
  iterations: 491
  sha256:
    gait_p0_80.yaml: 59af30155be3d82bf827b85a52d2b2319c31772e8b33aed8725348268dfe0c74
    gait_p0_80.npz: 0eda313b94b471494b1e4a8dd171920b500154204317511b25147aa1bf67a467
    gait_p0_80_fit.npz: 247542b639b7d5e5fdb9c8194917b829f81c77e7c28641880805ad26cfa03fff
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 0.9
  problem_key: c12ef22d0d141ad6
  stem: gait_p0_90
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3877.8641095207804
    torque: 3752.423316057607
    posture: 125.44079346317369
  solve_time_s: 136.42044045000148
  iterations: 411
  sha256:
    gait_p0_90.yaml: 2d7165bef11482a6359152009541054734448a7a8324c70e47854f85b6192d8e
    gait_p0_90.npz: 071f399ecf4a6ae695ca24f6883b6bb5b70a6789308785f4aacd470f09c830c2
    gait_p0_90_fit.npz: efc1607a7e8d6e4688ac42490719a7a9d637fad6eec8eff6bcae121ae36e096c
  fit_config:
    degree: 5
    num_samples: 101
- speed_mps: 1.0
  problem_key: 6598499b9ae5468c
  stem: gait_p1_00
  status: solved
  solver_status: Algorithm stopped at a point that was converged, not to "desired"
    tolerances, but to "acceptable" tolerances (see the acceptable-... options). (IPOPT
    status 1)
  initial_guess: cold
  cost:
    total: 3991.7128431155634
    torque: 3869.4815779927153
    posture: 122.23126512284793
  solve_time_s: 110.73008187499727
  iterations: 282
  sha256:
    gait_p1_00.yaml: e5bff706e62f48a9b3622cde05d7dddd9fe43ce97715f1360578f331a8adb269
    gait_p1_00.npz: a8ffafd21b74a2c5e485c79aea19a3a146d073e50f2e4bf997de2960edd7e5bd
    gait_p1_00_fit.npz: c942be4723d8fd45df6534552aa3dd44a4f5907c83811d377733da26dbaf9156
  fit_config:
    degree: 5
    num_samples: 101
