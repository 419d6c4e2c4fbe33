# The handout's 2-link warm-up: the first two links of models/arm3.yaml.
name: arm2
gravity: [0.0, -9.81, 0.0]
links:
  - {length: 1.0, width: 0.05, height: 0.05, mass: 2.0}
  - {length: 0.8, width: 0.05, height: 0.05, mass: 1.5}
