model: model.yaml
stride_duration: 0.7
arm_swing: {amplitude_bw: 0.05, phase: 0.5}
mtp_stiffness: 30
initial:
  angles_deg: {trunk: 0, hip_r: 25, knee_r: 10, ankle_r: 0, hip_l: -10, knee_l: 60, ankle_l: -10}
  speeds_deg_per_s: {trunk: 0, hip_r: -100, knee_r: 200, ankle_r: -100, hip_l: 200, knee_l: -200, ankle_l: 100}
  trunk_velocity: [3.5, -0.3]
excitations: 0.3
