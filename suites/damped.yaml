# The default arm with joint damping (models/arm3_damped.yaml): does every
# adapter map the model's damping faithfully? Inverse dynamics includes
# D qd; the free swing loses energy to damping, so energy is not checked,
# only the trajectory against the damped reference.
name: damped
model: ../models/arm3_damped.yaml
timeout: 120
engines:
  - analytic:rnea
  - analytic:euler
  - analytic:rk4
  - mujoco:euler
  - mujoco:rk4
  - mujoco:implicit
  - bullet:euler
  - bullet:rk4
  - bullet-rigid
  - ode:step
scenarios:
  - name: inverse_dynamics
    type: inverse_dynamics
    states: 50
    seed: 3
    thresholds:
      # Round-off: measured <= 1.9e-15 relative (Bullet, derived), with D qd
      # included in tau: bound 1e-12.
      torque_max_rel: 1.0e-12
      mass_matrix_max_rel: 1.0e-12
      bias_max_rel: 1.0e-12
  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-4
    duration: 2.0
    thresholds:
      # Truncation at dt = 1e-4 against the damped reference (own error
      # 2.5e-13). MuJoCo/analytic RK4 measured 2.35e-13: bound 1e-10.
      # Bullet RK4 measured 2.8e-4: Bullet holds the damping torque -d qd
      # over the whole RK4 step, so damped Bullet RK4 is first order (its
      # adapter declares order 1): bound 8e-4. Euler variants 2.1e-3,
      # MuJoCo implicit 2.6e-3: 6e-3. Maximal coordinates 6.1e-4: 1.5e-3.
      trajectory_max_error:
        default: 6.0e-3
        analytic:rnea: 1.0e-10
        analytic:rk4: 1.0e-10
        mujoco:rk4: 1.0e-10
        bullet:rk4: 8.0e-4
        ode: 1.5e-3
        bullet-rigid: 1.5e-3
  - name: integrator_matched
    type: integrator_matched
    base: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-4
    duration: 1.0
    thresholds:
      # Same scheme and dt: round-off, measured 2.1e-15 rad. MuJoCo's Euler
      # (damping implicit) and damped Bullet RK4 (damping held over the step)
      # declare no matching scheme and are skipped with that reason.
      matched_trajectory_max_error: 1.0e-12
