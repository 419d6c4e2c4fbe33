# The contract's spatial headline arm: base yaw about the vertical (y, since
# gravity is along -y), shoulder pitch about z, roll of the last link about
# its own length (x). width != height on every link, so Ixx, Iyy and Izz all
# enter the dynamics. Axes are in each link's own frame (docs/conventions.md).
# Units: length/width/height [m], mass [kg].
name: arm3d
gravity: [0.0, -9.81, 0.0]
links:
  - {length: 1.0, width: 0.10, height: 0.05, mass: 2.0, axis: y}
  - {length: 0.8, width: 0.08, height: 0.05, mass: 1.5, axis: z}
  - {length: 0.6, width: 0.06, height: 0.04, mass: 1.0, axis: x}
