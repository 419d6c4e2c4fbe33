# Interruption (tests/reliability/interrupt.sh): two engines that hang on
# their first step, so validate and report are still running, with two
# child jobs, when the test signals them. The timeout is far beyond the
# test's wait, so only the signal ends them.
name: hang
model: ../../../models/arm2.yaml
timeout: 600
engines:
  - crashy:hang
  - {id: crashy:hang, label: crashy:hang-2}
  - analytic:rk4
scenarios:
  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2]
    dt: 1.0e-3
    duration: 0.2
