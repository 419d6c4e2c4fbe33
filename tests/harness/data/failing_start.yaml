# The CI gate: engines that fail to start fail (docs/metrics.md, "Checks").
# A bad option name, a bad option value and an engine that throws while
# building the arm each fail their checks with the reason; an engine that
# declares the arm unsupported is a skip; analytic:rk4's results are kept.
name: failing_start
model: ../../../models/arm2.yaml
timeout: 30
engines:
  - {id: mujoco:euler, options: {bogus: 1}}
  - {id: ode:quickstep, options: {iterations: -5}}
  - crashy:build_throw
  - crashy:build_unsupported
  - analytic:rk4
scenarios:
  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2]
    dt: 1.0e-3
    duration: 0.2
    thresholds:
      trajectory_max_error: 1.0e-8   # analytic:rk4 at dt = 1e-3 over 0.2 s: ~1e-12
