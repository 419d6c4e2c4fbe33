# A baseline run for tests/report/test_baseline.cpp: Bullet (RK4) as
# crossdyn configures it, on the free swing and inverse dynamics of arm3.
# baseline_degraded.yaml is the same suite with one option degraded.
# Thresholds are loose on purpose: the degraded engine passes them, so only
# the baseline can catch it.
name: baseline
model: ../../../models/arm3.yaml
engines:
  - {id: bullet:rk4, label: bullet}
  - analytic:euler
scenarios:
  - name: inverse_dynamics
    type: inverse_dynamics
    states: 10
    seed: 1
    thresholds:
      torque_max_rel: 1.0e-12
  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-3
    duration: 1.0
    sample_interval: 0.01
    thresholds:
      trajectory_max_error: 1.0
      energy_drift_max: 1.0
