# The handout's printed 2-link equations (analytic:handout, mistakes kept)
# beside the correct model: this suite must exit 1 and name the terms the
# handout got wrong -- the mass matrix (H11) and the Coriolis/velocity terms
# -- while gravity and the correct model pass. See docs/derivation.md.
name: handout
model: ../models/arm2.yaml
engines:
  - analytic:handout   # as printed
  - analytic:closed    # the handout's closed form, corrected
  - analytic:rnea      # independent Newton-Euler
  - mujoco:rk4         # an engine, for scale
scenarios:
  - name: inverse_dynamics
    type: inverse_dynamics
    states: 50
    seed: 7
    thresholds:
      # Round-off for a correct model: measured <= 1e-15 relative (bound
      # 1e-12, the contract's). The handout's H11 error is m2 a2^2 / 4 =
      # 0.24 kg m^2 on a matrix of norm ~4: no tolerance could hide it.
      torque_max_rel: 1.0e-12
      mass_matrix_max_rel: 1.0e-12
      bias_max_rel: 1.0e-12
      gravity_max_rel: 1.0e-12
      coriolis_max_rel: 1.0e-12
  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2]
    dt: 1.0e-3
    duration: 1.0
    thresholds:
      # A correct model with RKF78 (closed, rnea) follows the reference to
      # round-off (measured 1.7e-15: bound 1e-12); mujoco:rk4 at dt = 1e-3
      # to its 4th-order truncation (measured 5.6e-10: bound 1.5e-9). The
      # handout's printed model is not even energy-consistent: it diverges.
      trajectory_max_error: {default: 1.0e-12, mujoco:rk4: 1.5e-9}
