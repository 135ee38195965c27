# Dev2 environment: a hospital ward with two patients, two IV poles and an oxygen tank.
name: hospital ward
start: [5.0, 5.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: patient, position: [3.4, 3.0], margin: 0.7}
  - {type: IV pole, aliases: [drip stand, iv stand], position: [2.6, 3.8], margin: 0.3}
  - {type: oxygen tank, position: [1.8, 1.6], margin: 0.4}
  - {type: patient, position: [0.8, 2.0], margin: 0.7}
  - {type: IV pole, position: [1.4, 0.4], margin: 0.3}
