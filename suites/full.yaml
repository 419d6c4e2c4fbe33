# The long suite, for reports: more states, 10 s energy runs at two steps,
# a wider timestep sweep and ODE/Bullet solver settings side by side.
# Thresholds are those of suites/ci.yaml where the scenario is the same;
# the 10 s energy runs carry only bounds measured here (see each comment).
# Run:  ./build/crossdyn report suites/full.yaml --out reports/full
# (about 2 minutes on 2 cores; speeds are measured with one job at a time
# so that engines are timed side by side, not against each other).
name: full
model: ../models/arm3.yaml
timeout: 600
jobs: 1
# The references in quad (IEEE binary128) at 1e-20 per step, checked against
# quad at 1e-22: 10-18x the CPU of ci.yaml's long double (bench_analytic,
# BM_Reference; docs/performance.md), for an own error set by the doubles
# the trajectory is stored in (docs/metrics.md, "The reference").
reference: {precision: quad, tolerance: 1.0e-20}
engines:
  - analytic:rnea
  - analytic:euler
  - analytic:rk4
  - mujoco:euler
  - mujoco:rk4
  - mujoco:implicit
  - bullet:euler
  - bullet:rk4
  - bullet-f32:euler
  - bullet-f32:rk4
  - bullet-rigid
  - {id: bullet-rigid, options: {iterations: 50}, label: bullet-rigid iterations=50}
  - ode:step
  - ode:quickstep
  - {id: ode:quickstep, options: {iterations: 100}, label: ode:quickstep iterations=100}

scenarios:
  - name: inverse_dynamics
    type: inverse_dynamics
    states: 500
    seed: 2
    thresholds:
      # Round-off, as in suites/ci.yaml.
      torque_max_rel: {default: 1.0e-12, bullet-f32: 1.0e-5}
      mass_matrix_max_rel: {default: 1.0e-12, bullet-f32: 1.0e-5}
      bias_max_rel: {default: 1.0e-12, bullet-f32: 1.0e-5}
      gravity_max_rel: {default: 1.0e-12, bullet-f32: 1.0e-5}
      coriolis_max_rel: {default: 1.0e-12, bullet-f32: 1.0e-5}

  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-4
    duration: 2.0
    thresholds:
      # As suites/ci.yaml (same scenario; RK4 measured 1.05e-12, truncation:
      # 3e-12; rnea 2.16e-13, round-off: 2e-11). float32 RK4: not bounded here.
      trajectory_max_error:
        default: 1.0e-2
        analytic:rk4: 3.0e-12
        mujoco:rk4: 3.0e-12
        bullet:rk4: 3.0e-12
        analytic:rnea: 2.0e-11
        ode: 2.0e-3
        bullet-rigid: 2.0e-3

  # Energy over a long horizon (the trajectory itself is chaotic and is not
  # compared past a few seconds; time_to_divergence says when it leaves 1e-3 rad).
  - name: energy_10s_dt1e-3
    type: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-3
    duration: 10.0
    sample_interval: 0.02
  - name: energy_10s_dt1e-4
    type: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-4
    duration: 10.0
    sample_interval: 0.02

  - name: driven
    type: driven
    q0: [0.0, 0.5, -0.5]
    dt: 1.0e-4
    duration: 2.0
    torque_amplitude: [20.0, 8.0, 3.0]
    torque_frequency: [0.7, 1.3, 2.1]

  - name: zero_gravity_spin
    type: zero_gravity_spin
    q0: [0.0, 0.4, -0.3]
    qd0: [1.0, -0.5, 2.0]
    dt: 1.0e-4
    duration: 5.0

  - name: timestep_sweep
    type: timestep_sweep
    base: free_swing
    q0: [0.3, -0.2, 0.1]
    dts: [8.0e-3, 4.0e-3, 2.0e-3, 1.0e-3, 5.0e-4, 2.5e-4]
    duration: 0.5
    sample_interval: 0.04
    engines: [analytic:euler, analytic:rk4, mujoco:euler, mujoco:rk4, mujoco:implicit, bullet:euler, bullet:rk4,
              bullet-f32:euler, bullet-f32:rk4, bullet-rigid, bullet-rigid iterations=50, ode:step, ode:quickstep,
              ode:quickstep iterations=100]
    thresholds:
      # As suites/ci.yaml; points below 100x the reference's own error or
      # at the float32 floor are left out of the fit (docs/metrics.md):
      # float32 RK4 has none left (its error is round-off at every dt), so
      # it is reported, not checked.
      convergence_order_error: {default: 0.15, bullet-f32:rk4: none}

  - name: integrator_matched
    type: integrator_matched
    base: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-4
    duration: 2.0
    thresholds:
      matched_trajectory_max_error: {default: 1.0e-12, bullet-f32: 1.0e-4}
