# The contract's default arm: three uniform solid cuboid links, base to tip.
# Units: length/width/height [m], mass [kg], damping [N·m·s/rad].
name: arm3
gravity: [0.0, -9.81, 0.0]
links:
  - {length: 1.0, width: 0.05, height: 0.05, mass: 2.0}
  - {length: 0.8, width: 0.05, height: 0.05, mass: 1.5}
  - {length: 0.6, width: 0.05, height: 0.05, mass: 1.0, damping: 0.0}
