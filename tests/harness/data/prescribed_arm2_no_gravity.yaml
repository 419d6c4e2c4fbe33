# Two links without gravity, for the metrics-by-hand tests: released straight
# and spinning, the arm turns rigidly, so the reference is q_ref = q0 + qd0 t
# exactly and the energy scale is the initial kinetic energy
# S = ½ ω² Σ (Izz_i + m_i d_i²), d_i the distance of link i's centre from the base.
name: prescribed_arm2_no_gravity
gravity: [0.0, 0.0, 0.0]
links:
  - {length: 1.0, width: 0.1, height: 0.1, mass: 3.0}
  - {length: 0.5, width: 0.1, height: 0.1, mass: 1.0}
