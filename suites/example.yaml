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
  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-3
    duration: 1.0
    sample_interval: 0.01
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
  - name: integrator_matched
    type: integrator_matched
    base: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-3
    duration: 0.5
    sample_interval: 0.01
