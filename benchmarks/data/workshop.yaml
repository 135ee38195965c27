# A held-out environment for the interpreter benchmark: three other obstacle types.
name: workshop
start: [-5.0, -5.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: bicycle, position: [-1.0, -3.0], margin: 0.5}
  - {type: baby, position: [-3.0, -1.0], margin: 0.5}
  - {type: trash can, position: [-2.5, -3.5], margin: 0.4}
