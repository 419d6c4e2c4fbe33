# crossdyn's CI suite: every engine this project builds, every scenario
# type, on the default planar 3-link arm (arm3) and the contract's spatial
# 3-link arm (arm3d, joints about y, z, x: Ixx, Iyy, Izz and gyroscopic
# terms all enter); finishes in well under a minute on 2 cores.
#
# Threshold policy (docs/metrics.md): a bound is either
#  - round-off: a figure that only floating-point rounding sets, bounded at
#    about 100x the value measured (so a real modelling error, >= 1e-6,
#    cannot hide under it), or
#  - truncation: a figure set by the integrator's order at this dt, bounded
#    at 2-3x the value measured (deterministic, so the margin only has to
#    absorb round-off and library-version noise; a 2x regression fails).
# "measured" figures are from `crossdyn validate suites/ci.yaml` on
# 2026-12-13 (MuJoCo 2.2.2, Bullet 3.24, ODE 0.16.2; DART 6.12.1 added
# 2026-12-14, its figures named below). arm3d's figures, bounds for that
# model only (`arm3d/KEY`, docs/suites.md), and the kinematics scenario are
# from `crossdyn validate suites/ci.yaml` on 2026-12-14 (this build: DART
# 6.12.1, Simbody 3.7 too).
name: ci
models: [../models/arm3.yaml, ../models/arm3d.yaml]
timeout: 120          # s per engine x scenario job; the slowest takes ~2 s
# The references: RKF78 on the fast dynamics in long double at 1e-18 per
# step, checked against quad at 1e-20 (docs/metrics.md, "The reference").
# Own error measured <= 8.9e-16 rad on every scenario of both arms (goal
# 1e-15; long double is the cheapest precision that reaches it: double at
# 1e-13 leaves 1e-12 over the free swing). quad references: suites/full.yaml.
reference: {precision: long double, tolerance: 1.0e-18}
engines:
  - analytic:rnea     # independent Newton-Euler formulation of the reference
  - analytic:euler    # the analytic model stepped with the engines' schemes
  - analytic:rk4
  - mujoco:euler
  - mujoco:rk4
  - mujoco:implicit
  - bullet:euler
  - bullet:rk4
  - bullet-f32:euler  # single-precision Bullet, its own plugin
  - bullet-rigid      # btRigidBody + btHingeConstraint, maximal coordinates
  - ode:step
  - ode:quickstep
  - dart:euler        # DART 6.12 World::step (semi-implicit Euler)
  - simbody:euler         # Simbody's SemiExplicitEuler (matches analytic:euler)
  - simbody:rkm           # Runge-Kutta-Merson, fixed step (4th order, not classic RK4)
  - simbody:verlet        # Verlet, fixed step (velocity by functional iteration)
  - simbody:rkm-adaptive  # error-controlled, accuracy 1e-14: a second reference
  # simbody explicit-euler, rk2, rk3, rkf and rkf-adaptive: tests/engines/simbody
  # only (rkf-adaptive cost 18 s of CPU here, a sixth of the suite, and adds
  # nothing rkm-adaptive, the second reference, does not)

scenarios:
  - name: inverse_dynamics
    type: inverse_dynamics
    states: 50
    seed: 1
    thresholds:
      # Round-off: measured <= 1.9e-15 relative for every float64 engine
      # (1.4e-15 Bullet, derived from n + 1 forward solves; DART 1.3e-16
      # torque, <= 4.8e-16 every term); the contract's bar is 1e-12.
      # float32 Bullet measured 7.9e-7: bound 1e-5. Simbody
      # (native, every variant) measured 6.0e-16 (coriolis). arm3d: float64
      # <= 1.3e-15 (MuJoCo gravity), float32 2.2e-7: the same bounds.
      torque_max_rel: {default: 1.0e-12, bullet-f32: 1.0e-5}
      mass_matrix_max_rel: {default: 1.0e-12, bullet-f32: 1.0e-5}
      bias_max_rel: {default: 1.0e-12, bullet-f32: 1.0e-5}
      gravity_max_rel: {default: 1.0e-12, bullet-f32: 1.0e-5}
      coriolis_max_rel: {default: 1.0e-12, bullet-f32: 1.0e-5}

  - name: kinematics
    type: kinematics
    states: 50
    seed: 1
    thresholds:
      # Round-off: every engine offers the tip and its 6 x N Jacobian.
      # float64 measured <= 1.0e-15 m (tip, Bullet on arm3) and <= 1.3e-15
      # (Jacobian, MuJoCo, Bullet, ODE, on arm3d), 5.8e-16 relative; the
      # analytic variants 0 (the same forward kinematics): bounds 1e-13,
      # 5e-14. float32 Bullet measured 7.1e-7 m (arm3d), 7.4e-7 and 3.2e-7
      # relative (arm3): 1e-4, 3e-5.
      tip_position_max_abs: {default: 1.0e-13, bullet-f32: 1.0e-4}
      tip_jacobian_max_abs: {default: 1.0e-13, bullet-f32: 1.0e-4}
      tip_jacobian_max_rel: {default: 5.0e-14, bullet-f32: 3.0e-5}

  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-4
    duration: 2.0
    sample_interval: 0.01
    thresholds:
      # Measured against the long-double reference (own error 2.2e-16 rad,
      # arm3d 5.6e-17), 2026-12-14: RK4 9.87e-13 (analytic), 1.05e-12
      # (mujoco, bullet), the three agreeing to 2-3 digits: RK4's truncation
      # at dt 1e-4, bound 3e-12 (2.9x). analytic:rnea (RKF78 in double)
      # 2.16e-13: round-off, 2e-11 (~100x). arm3d: all RK4-class <= 4.8e-14
      # (rnea), inside these bounds.
      # Euler variants: first-order truncation, measured 4.5e-3 (euler, DART
      # the same to all printed digits) and 5.0e-3 (implicit): bound 1e-2.
      # Maximal coordinates (ODE, Bullet rigid), measured 7.7e-4: bound 2e-3.
      trajectory_max_error:
        default: 1.0e-2
        analytic:rk4: 3.0e-12
        mujoco:rk4: 3.0e-12
        bullet:rk4: 3.0e-12
        analytic:rnea: 2.0e-11
        ode: 2.0e-3
        bullet-rigid: 2.0e-3
        # Simbody, measured: euler 4.54e-3 (as mujoco:euler), verlet 1.13e-6
        # (2nd-order truncation: 3x); rkm 1.90e-13 (Merson's truncation at
        # dt 1e-4: 6e-13, 3.2x); rkm-adaptive 1.75e-13 (its accuracy 1e-14
        # per step, error-controlled truncation: 5e-13, 2.9x). arm3d: both
        # 1.11e-14.
        simbody: 6.0e-13
        simbody:euler: 1.0e-2
        simbody:verlet: 3.0e-6
        simbody:rkm-adaptive: 5.0e-13
        # arm3d (RK4-class engines <= 4.8e-14, measured: the bounds above). Euler variants (DART, Simbody's too) 2.07e-4,
        # float32 2.09e-4: 5e-4. Bullet rigid 2.06e-4: 5e-4. ODE 6.37e-3, all
        # of it the roll joint of the thin last link (its tip error is
        # Euler's, 2.9e-4): ODE's implicit gyroscopic torque, first order
        # (docs/engines.md, ODE): 1.5e-2. Simbody verlet 2.41e-8: 7e-8.
        arm3d/default: 5.0e-4
        arm3d/bullet-rigid: 5.0e-4
        arm3d/ode: 1.5e-2
        arm3d/simbody:euler: 5.0e-4
        arm3d/simbody:verlet: 7.0e-8
      # |E - E0| / energy_scale. RK4 and rnea: round-off, measured 3.4e-14:
      # bound 1e-11. Euler variants (DART too) measured 1.3e-3: 3e-3. Maximal
      # coordinates measured 1.5e-4: 4e-4.
      energy_drift_max:
        default: 3.0e-3
        analytic:rk4: 1.0e-11
        mujoco:rk4: 1.0e-11
        bullet:rk4: 1.0e-11
        analytic:rnea: 1.0e-11
        ode: 4.0e-4
        bullet-rigid: 4.0e-4
        # Simbody: euler 1.28e-3 (3e-3 as the Euler variants); verlet 1.15e-7
        # (truncation, 3x); rkm 1.6e-14, adaptive 1.1e-14 and 2.7e-14
        # (round-off: 1e-11 as RK4).
        simbody: 1.0e-11
        simbody:euler: 3.0e-3
        simbody:verlet: 3.5e-7
        # arm3d: RK4-class <= 8.7e-15 (bounds above). Euler variants 3.88e-5
        # (float32), maximal 3.98e-5 (ODE quickstep): 1e-4. Verlet 6.1e-9:
        # 1.8e-8.
        arm3d/default: 1.0e-4
        arm3d/ode: 1.0e-4
        arm3d/bullet-rigid: 1.0e-4
        arm3d/simbody:euler: 1.0e-4
        arm3d/simbody:verlet: 1.8e-8
      # metres, maximal-coordinate engines only (the others cannot
      # separate); measured 2.8e-6 (Bullet rigid), 2.5e-6 (ODE): bound 1e-5.
      # arm3d 4.5e-7 (Bullet rigid), 3.7e-7 (ODE): 1e-6.
      joint_separation_max: {ode: 1.0e-5, bullet-rigid: 1.0e-5, arm3d/ode: 1.0e-6, arm3d/bullet-rigid: 1.0e-6}

  - name: driven
    type: driven
    q0: [0.0, 0.5, -0.5]
    dt: 1.0e-4
    duration: 1.0
    # N·m. arm3d's joint 3 rolls its last link about its own length
    # (Ixx 4.3e-4 kg·m²): 3 N·m there would spin it at ~500 rad/s, so it
    # gets 5 mN·m (~1 rad over the second, like the other joints).
    torque_amplitude: {arm3: [20.0, 8.0, 3.0], arm3d: [20.0, 8.0, 0.005]}
    torque_frequency: [0.7, 1.3, 2.1]    # Hz
    thresholds:
      # Against the long-double reference (own error 8.9e-16 rad, arm3d
      # 4.4e-16): RK4 3.89e-12 (analytic), 3.88e-12 (mujoco, bullet): RK4's
      # truncation, 1e-11 (2.6x). analytic:rnea 2.09e-14 (arm3d 3.8e-14):
      # round-off, 3e-12 (~100x of the larger).
      # Euler variants (DART too) 6.3e-3, implicit 3.1e-3: 1.5e-2. Maximal
      # 2.6e-3: 6e-3.
      trajectory_max_error:
        default: 1.5e-2
        analytic:rk4: 1.0e-11
        mujoco:rk4: 1.0e-11
        bullet:rk4: 1.0e-11
        analytic:rnea: 3.0e-12
        ode: 6.0e-3
        bullet-rigid: 6.0e-3
        # Simbody: euler 6.34e-3 (1.5e-2 as the Euler variants); verlet
        # 4.56e-6 (truncation, ~2.6x); rkm 2.58e-12 (Merson's truncation:
        # 7e-12, 2.7x); rkm-adaptive 1.51e-14 (arm3d 1.73e-14): 2e-12
        # (round-off: ~100x).
        simbody: 7.0e-12
        simbody:euler: 1.5e-2
        simbody:verlet: 1.2e-5
        simbody:rkm-adaptive: 2.0e-12
        # arm3d (its torques above): RK4-class <= 5.8e-14 (mujoco:rk4),
        # inside the bounds above. Euler variants 6.58e-4, implicit 9.34e-4:
        # 2e-3. Bullet rigid 2.84e-4: 7e-4. ODE 3.35e-2, the roll joint again
        # (tip 4.3e-4, as Bullet rigid's): 7e-2. Verlet 7.5e-8: 2e-7.
        arm3d/default: 2.0e-3
        arm3d/bullet-rigid: 7.0e-4
        arm3d/ode: 7.0e-2
        arm3d/simbody:euler: 2.0e-3
        arm3d/simbody:verlet: 2.0e-7
      # |E - E0 - W| / energy_scale, W the work of the held torques.
      # RK4 measured 7.6e-13: 1e-10. Euler (DART too) 2.8e-3, implicit
      # 2.2e-3: 6e-3.
      # Maximal 2.75e-4: 6e-4.
      work_energy_residual_max:
        default: 6.0e-3
        analytic:rk4: 1.0e-10
        mujoco:rk4: 1.0e-10
        bullet:rk4: 1.0e-10
        analytic:rnea: 1.0e-10
        ode: 6.0e-4
        bullet-rigid: 6.0e-4
        # Simbody: euler 2.82e-3 (6e-3); verlet 3.9e-6 (truncation: 1e-5);
        # rkm 5.3e-12, adaptive 1.8e-14 and 3.6e-13 (1e-10 as RK4).
        simbody: 1.0e-10
        simbody:euler: 6.0e-3
        simbody:verlet: 1.0e-5
        # arm3d: RK4-class <= 7.2e-15. Euler variants 1.21e-4, implicit
        # 1.45e-4: 4e-4. Maximal 8.4e-5 (Bullet rigid), 8.6e-5 (ODE): 2e-4.
        # Verlet 2.34e-8: 7e-8.
        arm3d/default: 4.0e-4
        arm3d/ode: 2.0e-4
        arm3d/bullet-rigid: 2.0e-4
        arm3d/simbody:euler: 4.0e-4
        arm3d/simbody:verlet: 7.0e-8
      # m; measured 1.4e-5 (arm3d 1.41e-6 Bullet rigid, 6.7e-7 ODE)
      joint_separation_max: {ode: 5.0e-5, bullet-rigid: 5.0e-5, arm3d/ode: 2.0e-6, arm3d/bullet-rigid: 4.0e-6}

  - name: zero_gravity_spin
    type: zero_gravity_spin
    q0: [0.0, 0.4, -0.3]
    qd0: [1.0, -0.5, 2.0]
    dt: 1.0e-4
    duration: 2.0
    thresholds:
      # Without gravity the scale is the initial kinetic energy. RK4 and rnea:
      # round-off, measured 3.2e-14: 1e-11. Euler variants 7.2e-5 (f32),
      # 6.7e-5 (DART too): 2e-4. Maximal 1.2e-7: 1e-6.
      energy_drift_max:
        default: 2.0e-4
        analytic:rk4: 1.0e-11
        mujoco:rk4: 1.0e-11
        bullet:rk4: 1.0e-11
        analytic:rnea: 1.0e-11
        ode: 1.0e-6
        bullet-rigid: 1.0e-6
        # Simbody: euler 6.74e-5 (2e-4); verlet 3.84e-9 (truncation: 1.2e-8);
        # rkm and adaptive <= 4.5e-14 (round-off: 1e-11 as RK4).
        simbody: 1.0e-11
        simbody:euler: 2.0e-4
        simbody:verlet: 1.2e-8
        # arm3d: RK4-class <= 2.6e-14. Euler variants 4.01e-5, implicit
        # 4.37e-5, float32 4.53e-5: 1e-4. Maximal 5.31e-6 (Bullet rigid),
        # 5.26e-6 (ODE), the gyroscopic terms of their Euler steps: 1.5e-5.
        # Verlet 8.5e-10: 2.5e-9.
        arm3d/default: 1.0e-4
        arm3d/ode: 1.5e-5
        arm3d/bullet-rigid: 1.5e-5
        arm3d/simbody:euler: 1.0e-4
        arm3d/simbody:verlet: 2.5e-9
      # |L - L0| / |L0| about the base. RK4 1.6e-14: 1e-11. Euler variants
      # 4.9e-5 (DART 4.7e-5): 1.5e-4. Maximal 8.8e-6: 3e-5.
      momentum_drift_max:
        default: 1.5e-4
        analytic:rk4: 1.0e-11
        mujoco:rk4: 1.0e-11
        bullet:rk4: 1.0e-11
        analytic:rnea: 1.0e-11
        ode: 3.0e-5
        bullet-rigid: 3.0e-5
        # Simbody: euler 4.69e-5 (1.5e-4); verlet 1.47e-9 (truncation:
        # 4.5e-9); rkm and adaptive <= 2.3e-14 (round-off: 1e-11 as RK4).
        simbody: 1.0e-11
        simbody:euler: 1.5e-4
        simbody:verlet: 4.5e-9
        # arm3d (about z_1 = world y): RK4-class <= 1.6e-14. Euler variants
        # 1.82e-5, implicit 2.24e-5, float32 2.07e-5: 5e-5. Bullet rigid
        # 1.01e-5: 3e-5 (as arm3). ODE step 7.7e-6: 2e-5; quickstep 7.56e-5,
        # its 20 SOR iterations unconverged on this chain (docs/engines.md,
        # ODE): 2e-4. Verlet 5.9e-10: 1.8e-9.
        arm3d/default: 5.0e-5
        arm3d/ode: 2.0e-5
        arm3d/ode:quickstep: 2.0e-4
        arm3d/simbody:euler: 5.0e-5
        arm3d/simbody:verlet: 1.8e-9

  - name: timestep_sweep
    type: timestep_sweep
    base: free_swing
    q0: [0.3, -0.2, 0.1]
    dts: [4.0e-3, 2.0e-3, 1.0e-3, 5.0e-4]
    duration: 0.5
    sample_interval: 0.02
    engines: [analytic:euler, analytic:rk4, mujoco:euler, mujoco:rk4, mujoco:implicit, bullet:euler,
              bullet:rk4, bullet-f32:euler, bullet-rigid, ode:step, ode:quickstep, dart:euler,
              simbody:euler, simbody:rkm, simbody:verlet]
    thresholds:
      # |fitted order - expected order| from the log-log fit over the dts:
      # measured <= 0.018 (Bullet rigid 0.982, ODE 0.986, RK4 4.004; DART
      # 1.004; Simbody euler 1.004, verlet 2.000, rkm 3.988): 0.15 fails an
      # engine whose order is off by a sixth. arm3d: <= 0.055 (Bullet rigid
      # 0.945, ODE step 0.969, the rest <= 0.0031), except ode:quickstep,
      # 0.602: at 20 SOR iterations its solver error, not the step, sets
      # the error on arm3d's chain (docs/engines.md, ODE, "Convergence"), so
      # it is measured and reported, not checked.
      convergence_order_error: {default: 0.15, arm3d/ode:quickstep: none}

  - name: integrator_matched
    type: integrator_matched
    base: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-4
    duration: 1.0
    thresholds:
      # Same scheme, same dt: only round-off separates engine and model.
      # Measured 5.9e-15 rad (Bullet), 4.1e-15 (MuJoCo, Simbody), 3.6e-15
      # (DART, energy 3.2e-15): 1e-12. Single
      # precision measured 2.5e-6: 2e-5 (arm3d float64 <= 1.1e-14 MuJoCo;
      # float32 1.7e-5 trajectory, 5.5e-7 energy: 1e-4). Engines without a matching scheme
      # (implicit, velocity-level solvers) are skipped with that reason.
      matched_trajectory_max_error: {default: 1.0e-12, bullet-f32: 2.0e-5, arm3d/bullet-f32: 1.0e-4}
      matched_energy_max: {default: 1.0e-12, bullet-f32: 2.0e-5}
