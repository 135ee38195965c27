# Held-out test environment: an office with a printer, a water cooler, two plant stands and an intern.
name: office
start: [-5.5, -4.5, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: printer, aliases: [copier, photocopier], position: [-3.6, -3.0], margin: 0.5}
  - {type: water cooler, position: [-2.2, -3.4], margin: 0.4}
  - {type: plant stand, position: [-2.8, -1.6], margin: 0.4}
  - {type: intern, position: [-1.4, -1.8], margin: 0.6}
  - {type: plant stand, position: [-0.6, -0.9], margin: 0.3}
