# Determinism (tests/reliability/determinism.sh): every engine family and
# every scenario type, short runs, both committed arms. Run twice and with
# --jobs 1 and 2; results.json (volatile fields stripped) and junit.xml
# must be byte-identical. The bounds only make JUnit testcases: they are
# loose, this suite tests repeatability, not accuracy.
name: determinism
models: [../../../models/arm3.yaml, ../../../models/arm3d.yaml]
timeout: 120
engines:
  - analytic:rnea
  - analytic:euler
  - analytic:rk4
  - {id: mujoco:rk4, optional: true}
  - {id: mujoco:implicit, optional: true}
  - {id: bullet:euler, optional: true}
  - {id: bullet-f32:euler, optional: true}
  - {id: bullet-rigid, optional: true}
  - {id: ode:step, optional: true}
  - {id: ode:quickstep, optional: true}
  - {id: dart:euler, optional: true}
  - {id: simbody:rkm, optional: true}
scenarios:
  - name: inverse_dynamics
    type: inverse_dynamics
    states: 5
    seed: 7
    thresholds:
      torque_max_rel: {default: 1.0e-3}
  - name: kinematics
    type: kinematics
    states: 5
    seed: 7
  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-3
    duration: 0.1
    sample_interval: 0.01
    thresholds:
      trajectory_max_error: {default: 1.0}
  - name: driven
    type: driven
    q0: [0.0, 0.5, -0.5]
    dt: 1.0e-3
    duration: 0.1
    sample_interval: 0.01
    torque_amplitude: [20.0, 8.0, 3.0]
    torque_frequency: [0.7, 1.3, 2.1]
  - name: zero_gravity_spin
    type: zero_gravity_spin
    q0: [0.0, 0.4, -0.3]
    qd0: [1.0, -0.5, 2.0]
    dt: 1.0e-3
    duration: 0.1
  - name: timestep_sweep
    type: timestep_sweep
    base: free_swing
    q0: [0.3, -0.2, 0.1]
    dts: [2.0e-3, 1.0e-3]
    duration: 0.1
    sample_interval: 0.02
  - name: integrator_matched
    type: integrator_matched
    base: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-3
    duration: 0.1
