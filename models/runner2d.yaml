# stride default model: a planar runner with 9 segments, 18 Hill muscles,
# passive joint torques, viscoelastic foot contact and an arm-swing force.
#
# A documented public reconstruction of the running model of Miller (2011,
# "Optimal Control of Human Running", UMass Amherst) and Miller, Umberger,
# Hamill & Caldwell (2012, Proc R Soc B 279:1498). Miller's own parameter
# tables are not public: values marked SUBSTITUTE are the best public stand-in
# (see docs/model.md, section "What is unknown"). Units are SI unless a key's
# name says otherwise. Every number of the model lives in this file.
name: runner2d
format_version: 1

body:
  mass: 61.0        # [kg] female runner (Miller 2011)
  height: 1.66      # [m]
  gravity: 9.81     # [m/s^2], along -y

# Frames: x forward, y up, z to the runner's right. Each segment's frame origin
# is its proximal joint; positions are [x, y] in that frame.
# Segments: de Leva 1996 (J Biomech 29:1223) Table 4, female, lengths scaled by
# 1.66/1.735, masses by 61.0 kg; HAT composite and foot/toes split are project
# estimates (toes = 13.8 % of the foot, as in OpenSim gait10dof18musc).
# Planar bodies need a valid 3-D inertia: I = diag(f0 izz, f1 izz, izz).
out_of_plane_inertia_factors: [1.0, 0.2]
segments:
  trunk:                       # head-arms-trunk, origin at the hip joint centre
    mass: 35.52
    com: [0.0, 0.334]
    izz: 1.60
    shoulder: [0.0, 0.506]     # arm-swing force point (hip to shoulder 0.506 m)
  thigh:                       # hip to knee 0.3526 m
    mass: 9.016
    com: [0.0, -0.1274]
    izz: 0.1485
  shank:                       # knee to ankle 0.4196 m
    mass: 2.934
    com: [0.0, -0.1826]
    izz: 0.0357
  foot:                        # rear foot, x along the sole; ankle 0.065 m above it
    mass: 0.678
    com: [0.021, -0.035]
    izz: 0.0016
  toes:                        # MTP to toe tip 0.058 m
    mass: 0.109
    com: [0.029, 0.0]
    izz: 0.00004

# The tree: a planar joint (rotation, x, y) from ground to the trunk at the hip
# centre, then per side four pins about z. `location` is the joint centre in the
# parent's frame; the child frame's origin sits on it. user_sign turns the
# Simbody angle into the reported one (hip flexion +, knee flexion +, ankle
# dorsiflexion +, MTP extension +): the knee pin is negative in flexion.
joints:
  - {name: hip,   parent: trunk, child: thigh, location: [0.0, 0.0],     user_name: hip_flexion,   user_sign: 1}
  - {name: knee,  parent: thigh, child: shank, location: [0.0, -0.3526], user_name: knee_flexion,  user_sign: -1}
  - {name: ankle, parent: shank, child: foot,  location: [0.0, -0.4196], user_name: ankle_dorsiflexion, user_sign: 1}
  - {name: mtp,   parent: foot,  child: toes,  location: [0.110, -0.065], user_name: mtp_extension, user_sign: 1}

forces:
  # Riener & Edrich 1999 (J Biomech 32:539) passive moments. Angles in DEGREES:
  # phi_H hip flexion +, phi_K knee flexion +, phi_A ankle PLANTARflexion +.
  # Each moment = sum of sign * exp(c0 + sum_j c_j (phi_j - shift_j)) + constant,
  # positive in flexion (hip, knee) and plantarflexion (ankle).
  - type: RienerEdrichPassive
    sides: [r, l]
    hip:
      constant: 8.072
      terms:
        - {sign: 1,  c0: 1.4655, hip: -0.0750, knee: -0.0034}
        - {sign: -1, c0: 1.3403, hip: 0.0305,  knee: -0.0226}
    knee:
      constant: -4.820
      terms:
        - {sign: 1,  c0: 1.800,  ankle: -0.0460, knee: -0.0352, hip: 0.0217}
        - {sign: -1, c0: -3.971, ankle: -0.0004, knee: 0.0495,  hip: -0.0128}
        - {sign: 1,  c0: 2.220,  knee: -0.150}   # 0.150, not the 1.50 typo of one public copy
    ankle:
      constant: -1.792
      terms:
        - {sign: 1,  c0: 2.1016,  ankle: -0.0843, knee: -0.0176}
        - {sign: -1, c0: -7.9763, ankle: 0.1949,  knee: 0.0008}
  # Viscous damping on every joint [N m s/rad] (Miller 2011).
  - type: JointDamping
    sides: [r, l]
    hip: 0.1
    knee: 0.1
    ankle: 0.5
    mtp: 1.0
  # MTP spring M = -k_mtp q_mtp; k_mtp is a control (decision variable,
  # 0..300 N m/rad, default 30) and lives in the solution file.
  - type: MtpSpring
    sides: [r, l]
  # Three-point viscoelastic contact per foot: F_y = A d^3 exp(-B ydot),
  # F_x = -mu F_y tanh(xdot/gamma). A: van den Bogert's gait2d value
  # (SUBSTITUTE); B, mu, gamma: Miller 2011.
  - type: FootContact
    sides: [r, l]
    stiffness: 5.0e7          # A [N/m^3]
    exponent: 3               # d^3
    damping: 0.85             # B [s/m]
    friction: 0.8             # mu
    friction_velocity: 0.1    # gamma [m/s]
    points:                   # foot geometry: project choice (SUBSTITUTE)
      - {name: heel, body: foot, station: [-0.050, -0.065]}
      - {name: mtp,  body: foot, station: [0.110, -0.065]}
      - {name: toe,  body: toes, station: [0.058, 0.0]}
  # Vertical force at the shoulder F = A_arm sin(4 pi t/T + phi_arm); A_arm and
  # phi_arm are controls (solution file).
  - type: ArmSwing
    body: trunk
    station: [0.0, 0.506]

# Hill muscles, two-component (CC in series with SEC; no parallel element, no
# pennation): van Soest & Bobbert 1993 contractile component, He et al. 1991
# activation dynamics with Umberger et al. 2003 time constants, Umberger et al.
# 2003/2010 energetics. Every muscle takes these values unless it sets its own.
muscle_defaults:
  type: HillMuscle
  specific_tension: 40.0      # sigma [N/cm^2] (Miller); Fo = PCSA sigma
  density: 1059.7             # rho [kg/m^3]; muscle mass = rho PCSA Lo
  fl_width: 0.56              # W (van Soest & Bobbert family value)
  fl_floor: 1.0e-5            # eps, F_iso = max(eps, 1 - ((lce - 1)/W)^2)
  vmax: 12.0                  # [Lo/s]
  a_rel_base: 0.1             # a_R = a_rel_base + a_rel_ft FT
  a_rel_ft: 0.4
  fv_activation_scaling: van_soest_1993   # b_R -> b_R min(1, factor a); or umberger_2003 (a_R a^exponent), none
  fv_activation_factor: 3.33
  fv_umberger_exponent: -0.3
  ecc_plateau: 1.45           # C_ecc (Miller)
  ecc_slope_factor: 2.0       # S_f
  ecc_break: 0.95             # linear continuation beyond this fraction of the asymptote (project choice)
  sec_strain_at_fo: 0.04      # k_SE = Fo / (strain Ls)^2
  tau_act: [80.0, -0.47]      # [ms] tau_act = c0 + c1 FT%  (Umberger et al. 2003)
  tau_deact: [90.0, -0.56]    # [ms] tau_deact = c0 + c1 FT%
  activation_min: 0.01        # a_min where activation divides
  path_length_scale: 0.922222 # 1.66 m / 1.80 m: the path polynomials are for the 1.80 m model
  # Removal study (study 2): switch one muscle property off, e.g. in an experiment's
  # model_changes `{muscles: all, set: {force_velocity: false}}`.
  force_velocity: true        # false: F_CE = a Fo F_iso at any CC velocity
  activation_dynamics: true   # false: a = u
  force_length: true          # false: F_iso = 1 at any length
  elastic_sec: true           # false: rigid SEC, L_CE = L_MT - Ls
  energetics:                 # Umberger et al. 2003 with the 2010 changes
    aerobic_scale: 1.5        # S: 1.5 aerobic (running), 1.0 anaerobic (sprinting)
    am_ft_coeff: 1.28         # h_AM = (am_ft_coeff FT% + am_const) A^am_exponent
    am_const: 25.0
    am_exponent: 0.6
    am_fl_base: 0.4           # h_AM *= (am_fl_base + (1 - am_fl_base) F_iso) when lce > 1
    am_floor: 1.0             # basal rate [W/kg]
    st_coeff: 100.0           # alpha_ST = st_coeff / vmax_ST
    ft_coeff: 153.0           # alpha_FT = ft_coeff / vmax_FT
    vmax_st_base: 0.05        # vmax_ST = vmax_st_base^vmax_st_exponent vmax
    vmax_st_exponent: 0.3
    lengthening_coeff: 0.3    # alpha_L = lengthening_coeff alpha_ST (Umberger 2010; 2003 used 4)

# SUBSTITUTE parameters: OpenSim gait10dof18musc (2015), lengths x 0.9222,
# force x (61.0/75.16)^(2/3) = 0.8701, PCSA = Fo/sigma; FT = 1 - slow-twitch
# ratio of OpenSim's metabolics version of the model. Paths: second-order fits
# of the 2015 path geometry (data/geometry/mtlength_poly2_gait10dof18musc_2015.csv),
# angles [rad] in user convention; one joint: c0 + c1 t1 + c2 t1^2; two joints:
# c0 + c1 t1 + c2 t2 + c3 t1^2 + c4 t2^2 + c5 t1 t2. Lengths for 1.80 m.
muscles:
  - name: ILP                 # iliopsoas (iliopsoas_r)
    pcsa: 50.9                # [cm^2]
    optimal_length: 0.0922    # Lo [m]
    slack_length: 0.1476      # Ls [m]
    ft: 0.50
    path: {coordinates: [hip], coefficients: [0.2597989, -0.03885124, -0.00114798]}
  - name: GLU                 # glutei (glut_max_r)
    pcsa: 42.3
    optimal_length: 0.1447
    slack_length: 0.0676
    ft: 0.45
    path: {coordinates: [hip], coefficients: [0.2059685, 0.05327132, -0.008609141]}
  - name: VAS                 # vasti (vasti_r)
    pcsa: 108.8
    optimal_length: 0.0987
    slack_length: 0.1070
    ft: 0.50
    path: {coordinates: [knee], coefficients: [0.1812388, 0.05184006, -0.007432425]}
  - name: BF                  # biceps femoris short head (bifemsh_r)
    pcsa: 17.5
    optimal_length: 0.1595
    slack_length: 0.0821
    ft: 0.47
    path: {coordinates: [knee], coefficients: [0.2489464, -0.03756572, 0.004173882]}
  - name: TA                  # tibialis anterior (tib_ant_r)
    pcsa: 65.3
    optimal_length: 0.0904
    slack_length: 0.2057
    ft: 0.30
    path: {coordinates: [ankle], coefficients: [0.3039401, -0.04503133, -0.006625161]}
  - name: SOL                 # soleus (soleus_r)
    pcsa: 111.7
    optimal_length: 0.0461
    slack_length: 0.2306
    ft: 0.20
    path: {coordinates: [ankle], coefficients: [0.2910326, 0.04498508, -0.004580077]}
  - name: RF                  # rectus femoris (rect_fem_r)
    pcsa: 25.4
    optimal_length: 0.1051
    slack_length: 0.2859
    ft: 0.61
    path: {coordinates: [hip, knee], coefficients: [0.406516, -0.04168622, 0.05806613, -0.00395045, -0.009478613, 0.0002328473]}
  - name: HAM                 # hamstrings (hamstrings_r)
    pcsa: 58.7
    optimal_length: 0.1005
    slack_length: 0.3006
    ft: 0.51
    path: {coordinates: [hip, knee], coefficients: [0.4263799, 0.05492018, -0.04332993, 0.00108929, 0.007765871, 7.018846e-06]}
  - name: GAS                 # gastrocnemius (gastroc_r)
    pcsa: 54.4
    optimal_length: 0.0830
    slack_length: 0.3320
    ft: 0.46
    path: {coordinates: [knee, ankle], coefficients: [0.4507031, -0.02490651, 0.04634553, 0.003465378, -0.002360747, -3.710884e-05]}

# Whole-body energetics (Umberger et al. 2003; Miller 2011).
energetics:
  resting_rate: 1.13          # [W/kg body mass]
  arm_swing_rate: 0.76        # [W/kg body mass]

# How a step is simulated (docs/simulation.md).
simulation:
  # ros2: stride's linearly implicit W-method (simulate/ros2_integrator.h),
  # about 30x faster than rk_merson at 1e-3 and within 0.1 deg and 0.02 BW of a
  # 1e-8 reference (`stride bench`). ros34pw2: the same machinery with a
  # 4-stage, third-order, stiffly accurate W-method; 4x more accurate GRF at
  # 2 ms but twice the realizations, and unstable above ~2.5 ms steps
  # (notes: issue-4c). Simbody's: rk_merson | rk_feldberg | rk3 | rk2 | cpodes |
  # semi_explicit_euler2 | verlet | explicit_euler.
  integrator: ros2
  # ros2: local error per step, weights 1 rad/m (q), 10 rad/s (u), |z| (z). Its
  # max_step, not this, sets the accuracy of the shipped step (0.09 deg at 0.1
  # and at 0.02); 0.1 only spares the small steps of the stiff transients
  # (196 steps instead of 248 on the shipped solution).
  accuracy: 0.1
  max_step: 0.002             # [s] ros2 records at its steps and interpolates onto the output grid
  max_step_flight: 0.006      # [s] ros2, while both feet are clear of the ground (smooth; 179 steps instead of 197)
  # ros2: steps one build of the muscles' and joints' Jacobian terms serves
  # (contact terms: every step). 3 saves ~4 % of the instructions within the
  # accuracy bars (notes: issue-4d) but moves the trajectory slightly; 1 keeps
  # every committed result re-simulating exactly as it was optimized.
  smooth_jacobian_steps: 1
  max_steps: 200000           # integrator steps per simulation (cap)
  max_cpu_seconds: 20.0       # CPU time per simulation (cap; not wall time, so load does not change results)
  fall:                       # a fall ends the step early
    min_hip_height: 0.5       # [m] trunk (hip) height
    max_trunk_tilt_deg: 45.0  # |trunk angle from vertical|
  contact_threshold_bw: 0.01  # vertical GRF above this is "contact" (gait events)
  sample_interval: 0.001      # [s] output grid
