# The default arm with viscous joint damping, for checking that every
# adapter maps the model's damping faithfully (tau includes D qd).
name: arm3_damped
gravity: [0.0, -9.81, 0.0]
links:
  - {length: 1.0, width: 0.05, height: 0.05, mass: 2.0, damping: 0.3}
  - {length: 0.8, width: 0.05, height: 0.05, mass: 1.5, damping: 0.1}
  - {length: 0.6, width: 0.05, height: 0.05, mass: 1.0, damping: 0.05}
