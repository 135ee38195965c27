# Held-out test environment: a laboratory with two centrifuges, two gas cylinders and a microscope.
name: lab
start: [-4.0, 5.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: centrifuge, position: [-3.0, 3.4], margin: 0.5}
  - {type: gas cylinder, aliases: [gas bottle], position: [-2.0, 3.6], margin: 0.4}
  - {type: microscope, aliases: [scope], position: [-1.6, 2.0], margin: 0.3}
  - {type: gas cylinder, position: [-2.4, 1.6], margin: 0.4}
  - {type: centrifuge, position: [-0.6, 1.2], margin: 0.6}
