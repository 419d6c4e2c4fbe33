# Metrics by hand: momentum drift, and energy drift from the joint state (the
# engine offers no energy). Joint rates reported as qd0 (1 − 0.05 t)
# (tests/harness/prescribed.hpp).
name: prescribed_spin
model: prescribed_arm2_no_gravity.yaml
timeout: 60
engines:
  - prescribed:spin
scenarios:
  - name: zero_gravity_spin
    type: zero_gravity_spin
    q0: [0.5, 0.0]
    qd0: [2.0, 0.0]
    dt: 1.0e-3
    duration: 2.0
    sample_interval: 0.01
