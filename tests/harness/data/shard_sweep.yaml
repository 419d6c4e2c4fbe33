# A small suite for the sharding tests (tests/harness/test_shard.cpp): two
# models, a scenario on one model only, one limited to one engine, a
# timestep sweep, and an optional engine this crossdyn lacks (runs that are
# "missing"). 3 engines + 1 missing: 4 x 2 + 4 x 2 + 4 + 1 x 2 = 22 jobs.
# Analytic engines only: fast.
name: shard_sweep
models: [../../../models/arm3.yaml, ../../../models/arm2.yaml]
engines:
  - analytic:rk4
  - analytic:euler
  - analytic:rnea
  - {id: no-such-engine, optional: true}
scenarios:
  - name: inverse_dynamics
    type: inverse_dynamics
    states: 5
    thresholds:
      torque_max_rel: 1.0e-12   # round-off: the analytic model against itself, 0 measured
  - name: free_swing
    type: free_swing
    q0: {arm3: [0.3, -0.2, 0.1], arm2: [0.3, -0.2]}
    dt: 1.0e-3
    duration: 0.1
  - name: spin_arm2
    type: zero_gravity_spin
    models: [arm2]
    q0: [0.0, 0.4]
    qd0: [1.0, -0.5]
    dt: 1.0e-3
    duration: 0.1
  - name: sweep
    type: timestep_sweep
    base: free_swing
    engines: [analytic:euler]
    q0: {arm3: [0.3, -0.2, 0.1], arm2: [0.3, -0.2]}
    dts: [4.0e-3, 2.0e-3, 1.0e-3]
    duration: 0.1
    sample_interval: 0.02
