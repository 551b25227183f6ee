# model of experiment sprint_removal_steady/no_fv (results/sprint_steady/model.yaml with the experiment's model_changes)
name: runner2d
format_version: 1
body:
  mass: 61.0
  height: 1.66
  gravity: 9.81
out_of_plane_inertia_factors: [1.0, 0.2]
segments:
  trunk:
    mass: 35.52
    com: [0.0, 0.334]
    izz: 1.60
    shoulder: [0.0, 0.506]
  thigh:
    mass: 9.016
    com: [0.0, -0.1274]
    izz: 0.1485
  shank:
    mass: 2.934
    com: [0.0, -0.1826]
    izz: 0.0357
  foot:
    mass: 0.678
    com: [0.021, -0.035]
    izz: 0.0016
  toes:
    mass: 0.109
    com: [0.029, 0.0]
    izz: 0.00004
joints:
  - {name: hip, parent: trunk, child: thigh, location: [0.0, 0.0], user_name: hip_flexion, user_sign: 1}
  - {name: knee, parent: thigh, child: shank, location: [0.0, -0.3526], user_name: knee_flexion, user_sign: -1}
  - {name: ankle, parent: shank, child: foot, location: [0.0, -0.4196], user_name: ankle_dorsiflexion, user_sign: 1}
  - {name: mtp, parent: foot, child: toes, location: [0.110, -0.065], user_name: mtp_extension, user_sign: 1}
forces:
  - type: RienerEdrichPassive
    sides: [r, l]
    hip:
      constant: 8.072
      terms:
        - {sign: 1, c0: 1.4655, hip: -0.0750, knee: -0.0034}
        - {sign: -1, c0: 1.3403, hip: 0.0305, knee: -0.0226}
    knee:
      constant: -4.820
      terms:
        - {sign: 1, c0: 1.800, ankle: -0.0460, knee: -0.0352, hip: 0.0217}
        - {sign: -1, c0: -3.971, ankle: -0.0004, knee: 0.0495, hip: -0.0128}
        - {sign: 1, c0: 2.220, knee: -0.150}
    ankle:
      constant: -1.792
      terms:
        - {sign: 1, c0: 2.1016, ankle: -0.0843, knee: -0.0176}
        - {sign: -1, c0: -7.9763, ankle: 0.1949, knee: 0.0008}
  - type: JointDamping
    sides: [r, l]
    hip: 0.1
    knee: 0.1
    ankle: 0.5
    mtp: 1.0
  - type: MtpSpring
    sides: [r, l]
  - type: FootContact
    sides: [r, l]
    stiffness: 5.0e7
    exponent: 3
    damping: 0.85
    friction: 0.8
    friction_velocity: 0.1
    points:
      - {name: heel, body: foot, station: [-0.050, -0.065]}
      - {name: mtp, body: foot, station: [0.110, -0.065]}
      - {name: toe, body: toes, station: [0.058, 0.0]}
  - type: ArmSwing
    body: trunk
    station: [0.0, 0.506]
muscle_defaults:
  type: HillMuscle
  specific_tension: 40.0
  density: 1059.7
  fl_width: 0.56
  fl_floor: 1.0e-5
  vmax: 12.0
  a_rel_base: 0.1
  a_rel_ft: 0.4
  fv_activation_scaling: van_soest_1993
  fv_activation_factor: 3.33
  fv_umberger_exponent: -0.3
  ecc_plateau: 1.45
  ecc_slope_factor: 2.0
  ecc_break: 0.95
  sec_strain_at_fo: 0.04
  tau_act: [80.0, -0.47]
  tau_deact: [90.0, -0.56]
  activation_min: 0.01
  path_length_scale: 0.922222
  force_velocity: true
  activation_dynamics: true
  force_length: true
  elastic_sec: true
  energetics:
    aerobic_scale: 1
    am_ft_coeff: 1.28
    am_const: 25.0
    am_exponent: 0.6
    am_fl_base: 0.4
    am_floor: 1.0
    st_coeff: 100.0
    ft_coeff: 153.0
    vmax_st_base: 0.05
    vmax_st_exponent: 0.3
    lengthening_coeff: 0.3
muscles:
  - name: ILP
    pcsa: 50.9
    optimal_length: 0.0922
    slack_length: 0.1476
    ft: 0.50
    path: {coordinates: [hip], coefficients: [0.2597989, -0.03885124, -0.00114798]}
    force_velocity: false
  - name: GLU
    pcsa: 42.3
    optimal_length: 0.1447
    slack_length: 0.0676
    ft: 0.45
    path: {coordinates: [hip], coefficients: [0.2059685, 0.05327132, -0.008609141]}
    force_velocity: false
  - name: VAS
    pcsa: 108.8
    optimal_length: 0.0987
    slack_length: 0.1070
    ft: 0.50
    path: {coordinates: [knee], coefficients: [0.1812388, 0.05184006, -0.007432425]}
    force_velocity: false
  - name: BF
    pcsa: 17.5
    optimal_length: 0.1595
    slack_length: 0.0821
    ft: 0.47
    path: {coordinates: [knee], coefficients: [0.2489464, -0.03756572, 0.004173882]}
    force_velocity: false
  - name: TA
    pcsa: 65.3
    optimal_length: 0.0904
    slack_length: 0.2057
    ft: 0.30
    path: {coordinates: [ankle], coefficients: [0.3039401, -0.04503133, -0.006625161]}
    force_velocity: false
  - name: SOL
    pcsa: 111.7
    optimal_length: 0.0461
    slack_length: 0.2306
    ft: 0.20
    path: {coordinates: [ankle], coefficients: [0.2910326, 0.04498508, -0.004580077]}
    force_velocity: false
  - name: RF
    pcsa: 25.4
    optimal_length: 0.1051
    slack_length: 0.2859
    ft: 0.61
    path: {coordinates: [hip, knee], coefficients: [0.406516, -0.04168622, 0.05806613, -0.00395045, -0.009478613, 0.0002328473]}
    force_velocity: false
  - name: HAM
    pcsa: 58.7
    optimal_length: 0.1005
    slack_length: 0.3006
    ft: 0.51
    path: {coordinates: [hip, knee], coefficients: [0.4263799, 0.05492018, -0.04332993, 0.00108929, 0.007765871, 7.018846e-06]}
    force_velocity: false
  - name: GAS
    pcsa: 54.4
    optimal_length: 0.0830
    slack_length: 0.3320
    ft: 0.46
    path: {coordinates: [knee, ankle], coefficients: [0.4507031, -0.02490651, 0.04634553, 0.003465378, -0.002360747, -3.710884e-05]}
    force_velocity: false
energetics:
  resting_rate: 1.13
  arm_swing_rate: 0.76
simulation:
  integrator: ros2
  accuracy: 0.1
  max_step: 0.002
  max_step_flight: 0.006
  smooth_jacobian_steps: 1
  max_steps: 200000
  max_cpu_seconds: 20.0
  fall:
    min_hip_height: 0.5
    max_trunk_tilt_deg: 45.0
  contact_threshold_bw: 0.01
  sample_interval: 0.001
