# Metrics by hand: the fitted convergence order. The engine's error grows as
# 200 dt² t rad, doubled at dt = 0.005 (tests/harness/prescribed.hpp), so
# the slope through dt = 0.02, 0.01, 0.005 is ln(0.032/0.004) / ln 4 = 1.5
# and any other choice of points gives another. In `timestep_sweep` the
# coarsest step's error (0.128 rad) is above the 0.1 rad cut and left out;
# in `all_fitted` every step is fitted.
name: prescribed_sweep
model: prescribed_arm2_no_gravity.yaml
timeout: 60
engines:
  - prescribed:sweep
scenarios:
  - name: timestep_sweep
    type: timestep_sweep
    base: free_swing
    q0: [0.5, 0.0]
    qd0: [2.0, 0.0]
    dts: [0.04, 0.02, 0.01, 0.005]
    duration: 0.4
    sample_interval: 0.04      # a multiple of every dt: same sample times
  - name: all_fitted
    type: timestep_sweep
    base: free_swing
    q0: [0.5, 0.0]
    qd0: [2.0, 0.0]
    dts: [0.02, 0.01, 0.005]
    duration: 0.4
    sample_interval: 0.04
