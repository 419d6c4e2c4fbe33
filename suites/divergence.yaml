# Divergence, every engine (docs/reliability.md, "Divergence"): each engine
# is driven to blow up, and the blow-up must be detected and located (the
# step, its time, the quantity that went non-finite or ran away). An engine
# that returns bounded numbers throughout, as if nothing had happened,
# fails `blowup_missed`.
#   ./build/crossdyn validate suites/divergence.yaml --out reports/divergence
name: divergence
model: ../models/arm3.yaml
timeout: 120
engines:
  - analytic:euler
  - analytic:rk4
  - mujoco:euler
  - mujoco:rk4
  - mujoco:implicit
  - bullet:euler
  - bullet:rk4
  - bullet-f32:euler
  - bullet-rigid
  - ode:step
  - ode:quickstep
  - dart:euler
  - simbody:euler
  - simbody:rkm
  - simbody:verlet
scenarios:
  # Torques far beyond the arm's (gravity torque ~30 N·m): |qdd| ~ 1e12
  # rad/s², so |qd| passes the runaway bound 1e6 rad/s within a few steps.
  - name: huge_torque
    type: divergence
    torque: [1.0e12, -1.0e12, 1.0e12]
    dt: 1.0e-3
    steps: 1000
    thresholds:
      blowup_missed: 0
  # A step far too large for the arm's fastest motion: released spinning
  # at 50 rad/s with dt = 0.5 s, explicit schemes gain energy every step
  # and run away within 2 steps (measured). The implicit and
  # velocity-level schemes (mujoco:implicit, bullet-rigid's sequential
  # impulses, ODE's step and quickstep) damp instead: measured bounded
  # over the 1000 steps (|q|, |qd| <= 1.2e4, <= 45, <= 61), which is their
  # stability, not a hidden blow-up, so they are measured and reported
  # here, not checked; the huge torque above blows every engine up.
  - name: huge_dt
    type: divergence
    q0: [0.3, -0.2, 0.1]
    qd0: [50.0, -50.0, 50.0]
    dt: 0.5
    steps: 1000
    thresholds:
      blowup_missed: {default: 0, mujoco:implicit: none, bullet-rigid: none, ode: none}
