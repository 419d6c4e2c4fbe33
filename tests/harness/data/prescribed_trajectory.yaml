# Metrics by hand (tests/harness/test_metrics_by_hand.cpp): trajectory error
# with angles wrapped, time to divergence, energy drift and its rate, joint
# separation, same-scheme comparison. The engine's motion and energy are
# prescribed in closed form (tests/harness/prescribed.hpp); no thresholds:
# the test reads the measured values from results.json.
name: prescribed_trajectory
model: prescribed_arm2_no_gravity.yaml
timeout: 60
engines:
  - prescribed:trajectory
scenarios:
  - name: free_swing
    type: free_swing
    q0: [0.5, 0.0]
    qd0: [2.0, 0.0]            # q1 passes π at t = 1.32 s: reported wrapped from there on
    dt: 1.0e-3
    duration: 2.0
    sample_interval: 0.01
    divergence_threshold: 0.03  # crossed between t = 0.34 and 0.35 s
  - name: never_diverges
    type: free_swing
    q0: [0.5, 0.0]
    qd0: [2.0, 0.0]
    dt: 1.0e-3
    duration: 2.0
    sample_interval: 0.01
    divergence_threshold: 0.1   # above the largest error, 0.0625 rad
  - name: matched
    type: integrator_matched
    base: free_swing
    q0: [0.5, 0.0]
    qd0: [2.0, 0.0]
    dt: 1.0e-3
    duration: 2.0
    sample_interval: 0.01
