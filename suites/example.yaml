# A small, fast suite for the committed example report (reports/example/):
# each scenario type once, five engine variants, short runs.
#   ./build/crossdyn report suites/example.yaml --out reports/example
name: example
model: ../models/arm3.yaml
engines:
  - analytic:rk4
  - mujoco:euler
  - mujoco:rk4
  - bullet:rk4
  - ode:step
timeout: 120
scenarios:
  - name: inverse_dynamics
    type: inverse_dynamics
    states: 20
    seed: 1
    thresholds:
      # Round-off: measured <= 1.9e-15 relative; the contract's bar 1e-12.
      torque_max_rel: 1.0e-12
      mass_matrix_max_rel: 1.0e-12
      bias_max_rel: 1.0e-12
  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-3
    duration: 1.0
    sample_interval: 0.01
    thresholds:
      # Truncation at dt = 1e-3 (measured: RK4 4.8e-9 rad, Euler 9.2e-3,
      # ODE 7.1e-3): 2-3x. Energy: RK4 2.6e-10, Euler 1.2e-2, ODE 1.3e-3.
      trajectory_max_error: {default: 2.0e-2, analytic:rk4: 1.5e-8, mujoco:rk4: 1.5e-8, bullet:rk4: 1.5e-8}
      energy_drift_max: {default: 3.0e-2, analytic:rk4: 1.0e-9, mujoco:rk4: 1.0e-9, bullet:rk4: 1.0e-9, ode: 3.0e-3}
  - name: driven
    type: driven
    q0: [0.0, 0.5, -0.5]
    dt: 1.0e-3
    duration: 1.0
    sample_interval: 0.01
    torque_amplitude: [20.0, 8.0, 3.0]
    torque_frequency: [0.7, 1.3, 2.1]
  - name: zero_gravity_spin
    type: zero_gravity_spin
    q0: [0.0, 0.4, -0.3]
    qd0: [1.0, -0.5, 2.0]
    dt: 1.0e-3
    duration: 1.0
    sample_interval: 0.01
  - name: timestep_sweep
    type: timestep_sweep
    base: free_swing
    q0: [0.3, -0.2, 0.1]
    dts: [8.0e-3, 4.0e-3, 2.0e-3, 1.0e-3]
    duration: 0.5
    sample_interval: 0.04
    thresholds:
      convergence_order_error: 0.15   # measured <= 0.022 (ODE 0.978)
  - name: integrator_matched
    type: integrator_matched
    base: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-3
    duration: 0.5
    sample_interval: 0.01
    thresholds:
      matched_trajectory_max_error: 1.0e-12   # round-off: measured 1.0e-15
