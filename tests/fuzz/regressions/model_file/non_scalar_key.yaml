# A spatial arm with oblique (non-coea. arm4_oblique
gravity: [0.0, -9.81, 0.0]
links:
  - {length: 0.9, width: 0.12, height: 0.06, mass: 2.5,  [0.48, 0.6, 0.64]}
  - {length: 0.5, widaxis: y}
  - {length: 0.7, width: 0.05, height: 0.09, mass: 1.8, axis: [0.48, 0.6, 0.64]}
  - {length: 0.5, width: 0.07, height: 0.04, mass: 1.2, axis: z}
  - {length: 0.4, width: 0.03, height: 0.05, mass: 0.6,
     axis: [0.28571428571428571, -0.42857142857142857, 0.85714685714285174]}
