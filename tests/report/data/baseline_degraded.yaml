# The degraded twin of baseline_good.yaml (tests/report/test_baseline.cpp).
# crossdyn configures it, on the free swing and inverse dynamics of arm3.
# baseline_degraded.yaml is the same suite with one option degraded.
# Thresholds are loose on purpose: the degraded engine passes them, so only
# the baseline can catch it.
name: baseline
model: ../../../models/arm3.yaml
engines:
  # Degraded: joint rates clamped at 4 rad/s (crossdyn sets 1e30; the
  # free swing reaches about 5 rad/s).
  - {id: bullet:rk4, label: bullet, options: {max_coordinate_velocity: 4.0}}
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
