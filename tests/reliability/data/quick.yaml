# Interruption during plotting (tests/reliability/interrupt.sh): a suite
# whose one job ends at once, so `report` reaches gnuplot (a fake one that
# writes half an image and hangs) before the test signals it.
name: quick
model: ../../../models/arm2.yaml
engines:
  - analytic:rk4
scenarios:
  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2]
    dt: 1.0e-3
    duration: 0.05
