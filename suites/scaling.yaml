# Cost against the arm's size, every engine (docs/performance.md, "Cost
# against the arm's size"): one step (dt 1e-4 s) and one inverse-dynamics
# call on generated arms of 2..64 equal links (`crossdyn model --links N`),
# planar and spatial, each the fastest of 5 blocks of 200 calls; the report
# plots both log–log with the fitted exponent p of t ∝ N^p in the legend.
# Timings are wall-clock figures of the machine: nothing here is checked,
# and one job runs at a time so engines are timed side by side, not
# against each other.
#   ./build/crossdyn report suites/scaling.yaml --out reports/scaling
name: scaling
models:
  - ../models/arm3.yaml
  - ../models/arm3d.yaml
timeout: 600
jobs: 1
engines:
  - mujoco:euler
  - bullet:euler
  - bullet-f32:euler
  - ode:step
  - dart:euler
  - simbody:euler
scenarios:
  # arm3 sets planar arms, arm3d spatial ones (axes y, z, x cycled); the
  # models' own links are not used.
  - name: cost_vs_links
    type: scaling
    links: [2, 4, 8, 16, 32, 64]
    steps: 200
    repetitions: 5
