# A suite listing an engine this crossdyn may lack (the test runs it with a
# crossdyn whose plugins folder holds only the analytic plugin): the missing
# engine fails the suite unless --allow-missing is given.
name: missing_engine
model: ../../../models/arm2.yaml
engines:
  - analytic:rk4
  - mujoco:rk4
scenarios:
  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2]
    dt: 1.0e-3
    duration: 0.2
    thresholds:
      trajectory_max_error: 1.0e-8   # analytic:rk4 at dt = 1e-3 over 0.2 s: ~1e-12
