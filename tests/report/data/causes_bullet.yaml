# Two deliberately broken Bullet configurations for tests/report/
# test_causes.cpp, each with the rule its likely cause must come from:
#  - joint rates clamped at 4 rad/s (crossdyn sets 1e30; the free swing
#    reaches about 5 rad/s): inverse dynamics agrees, the swing does not;
#  - Bullet's own default link damping (0.04; crossdyn sets 0): it acts in
#    the forward dynamics that Bullet's derived inverse dynamics uses, so
#    Coriolis and bias disagree while M and G (at zero velocity) agree.
# Bounds as suites/ci.yaml's for RK4 at this dt (measured 4.8e-9 rad,
# 2.6e-10 energy, tests/report/data/baseline_good.yaml): 1e-6.
name: causes
model: ../../../models/arm3.yaml
engines:
  - {id: bullet:rk4, label: bullet-clamped, options: {max_coordinate_velocity: 4.0}}
  - {id: bullet:rk4, label: bullet-damped, options: {link_damping: 0.04}}
scenarios:
  - name: inverse_dynamics
    type: inverse_dynamics
    states: 10
    seed: 1
    thresholds:
      torque_max_rel: 1.0e-12
      mass_matrix_max_rel: 1.0e-12
      bias_max_rel: 1.0e-12
      gravity_max_rel: 1.0e-12
      coriolis_max_rel: 1.0e-12
  - name: free_swing
    type: free_swing
    q0: [0.3, -0.2, 0.1]
    dt: 1.0e-3
    duration: 1.0
    sample_interval: 0.01
    thresholds:
      trajectory_max_error: 1.0e-6
      energy_drift_max: 1.0e-6
