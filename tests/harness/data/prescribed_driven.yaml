# Metrics by hand: the work-energy residual. The engine's energy is its
# initial value plus the work the torques did on its prescribed motion plus
# 0.05 J/s (tests/harness/prescribed.hpp), so E − E0 − W = 0.05 t.
name: prescribed_driven
model: prescribed_arm2_no_gravity.yaml
timeout: 60
engines:
  - prescribed:driven
scenarios:
  - name: driven
    type: driven
    q0: [0.5, 0.0]
    qd0: [2.0, 0.0]
    dt: 1.0e-3
    duration: 2.0
    sample_interval: 0.01
    torque_amplitude: [0.5, 0.2]   # N·m: W reaches 0.31 J, 3x the 0.1 J residual
    torque_frequency: [1.0, 2.5]   # Hz
    torque_phase: [0.3, 0.0]       # rad
