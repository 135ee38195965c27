# Test-set environment: two rose bushes, a wheelbarrow, a dog and a concrete planter.
name: backyard
start: [-6.0, -2.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: rose bush, aliases: [roses], position: [-4.2, -1.0], margin: 0.5}
  - {type: wheelbarrow, position: [-3.0, -1.8], margin: 0.6}
  - {type: dog, aliases: [doggy, rex], position: [-2.2, -0.4], margin: 0.4}
  - {type: concrete planter, position: [-1.2, -1.0], margin: 0.7}
  - {type: rose bush, position: [-1.6, 0.8], margin: 0.4}
