# Isolation test: four engines that crash, exit, hang or throw on their
# first step, beside one that works. validate must report each failure with
# its reason, keep analytic:rk4's results, and exit 1.
name: crashy
model: ../../../models/arm2.yaml
timeout: 3
engines:
  - crashy:abort
  - crashy:segv
  - crashy:exit
  - crashy:hang
  - crashy:throw
  - analytic:rk4
scenarios:
  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2]
    dt: 1.0e-3
    duration: 0.2
    thresholds:
      trajectory_max_error: 1.0e-8   # analytic:rk4 at dt = 1e-3 over 0.2 s: ~1e-12
