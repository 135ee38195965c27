# Test-set environment: grandpa, two radiators and an aquarium.
name: den
start: [-3.0, -6.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: grandpa, aliases: [grandad, granddad], position: [-1.8, -4.0], margin: 0.6}
  - {type: radiator, position: [-2.4, -2.6], margin: 0.4}
  - {type: aquarium, position: [-0.8, -2.4], margin: 0.7}
  - {type: radiator, position: [-0.2, -1.2], margin: 0.4}
