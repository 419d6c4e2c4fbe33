# The out-of-tree engine in a validation suite, beside crossdyn's own
# analytic model stepped with the same scheme. Run from crossdyn's tree:
#   CROSSDYN_PLUGIN_PATH=build crossdyn validate examples/out-of-tree-adapter/suite.yaml
# (outside it, point `model:` at an installed share/crossdyn/models/ file).
# Thresholds are round-off bounds, ~100x the figures measured with
# crossdyn 0.2 on 2026-12-14 (toychain is Newton-Euler in float64, so it agrees with the
# Lagrangian to round-off and steps exactly as analytic:euler does).
name: toychain
model: ../../models/arm3.yaml
engines:
  - toychain
  - analytic:euler
scenarios:
  - name: inverse_dynamics
    type: inverse_dynamics
    states: 50
    thresholds:
      # measured 3.9e-16 relative (torque), 1.4e-16 (M), 2.0e-16 (bias): 5e-14
      torque_max_rel: 5.0e-14
      mass_matrix_max_rel: 5.0e-14
      bias_max_rel: 5.0e-14
  - name: integrator_matched
    type: integrator_matched
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-4
    duration: 1.0
    thresholds:
      # same scheme, same dt: measured 1.9e-15 rad over 1 s: 2e-13
      matched_trajectory_max_error: 2.0e-13
  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-4
    duration: 2.0
    thresholds:
      # first-order truncation of semi-implicit Euler, measured 4.54e-3 rad: 1e-2
      trajectory_max_error: 1.0e-2
