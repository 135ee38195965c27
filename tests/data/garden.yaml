# A test environment with other obstacle types than the paper's: a plant and a dog.
name: garden
start: [0.0, -10.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: plant, position: [-1.0, -4.0], margin: 0.5}
  - {type: dog, position: [1.5, -3.0], margin: 0.5}
  - {type: plant, position: [-1.0, -2.0], margin: 0.5}
