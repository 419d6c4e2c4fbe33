# A spatial arm with oblique (non-coordinate) joint axes, in each link's own
# frame (docs/conventions.md): base yaw about the vertical y, an oblique
# shoulder, an elbow about z, and an oblique wrist. width != height on every
# link, so every inertia component enters the dynamics.
#
# The oblique axes are unit vectors: [0.48, 0.6, 0.64] exactly in decimal
# (0.2304 + 0.36 + 0.4096 = 1), and (2, -3, 6)/7 written to 17 significant
# digits (its length differs from 1 by less than 1e-16, far inside the
# loader's 1e-9). The loader scales each to length 1 in double precision.
# Units: length/width/height [m], mass [kg].
name: arm4_oblique
gravity: [0.0, -9.81, 0.0]
links:
  - {length: 0.9, width: 0.12, height: 0.06, mass: 2.5, axis: y}
  - {length: 0.7, width: 0.05, height: 0.09, mass: 1.8, axis: [0.48, 0.6, 0.64]}
  - {length: 0.5, width: 0.07, height: 0.04, mass: 1.2, axis: z}
  - {length: 0.4, width: 0.03, height: 0.05, mass: 0.6,
     axis: [0.28571428571428571, -0.42857142857142857, 0.85714285714285714]}
