# Two models in one suite (tests/harness/test_several_models.cpp): results
# keyed by model, a report section per model, JUnit names with the model.
# Joint vectors per model where the joint counts differ; a scenario limited
# to one model takes a plain list. Analytic engines only: fast.
name: two_models
models: [../../../models/arm3.yaml, ../../../models/arm2.yaml]
engines:
  - analytic:rk4
  - analytic:euler
scenarios:
  - name: inverse_dynamics
    type: inverse_dynamics
    states: 5
    thresholds:
      torque_max_rel: 1.0e-12   # round-off: the analytic model against itself, 0 measured
  - name: free_swing
    type: free_swing
    q0: {arm3: [0.3, -0.2, 0.1], arm2: [0.3, -0.2]}
    dt: 1.0e-3
    duration: 0.2
    thresholds:
      # truncation at dt 1e-3 over 0.2 s: analytic:euler measured 1.37e-3 (arm3),
      # 1.58e-3 (arm2) rad; analytic:rk4 3.6e-12 (arm3), 5.5e-13 (arm2)
      trajectory_max_error: {default: 4.0e-3, analytic:rk4: 1.0e-11}
  - name: spin_arm2
    type: zero_gravity_spin
    models: [arm2]
    q0: [0.0, 0.4]
    qd0: [1.0, -0.5]
    dt: 1.0e-3
    duration: 0.2
