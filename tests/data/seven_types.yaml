# Seven obstacle types around the way from start to goal: for the pictures' colours, labels and legend.
name: Living room
start: [-6.0, -6.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: vase, position: [-1.2, -3.2], margin: 0.5}
  - {type: toy, position: [-3.4, -1.4], margin: 0.4}
  - {type: cat, position: [-4.2, -4.6], margin: 0.4}
  - {type: glass table, position: [-2.4, -2.6], margin: 0.7}
  - {type: plant, position: [-0.6, -1.6], margin: 0.35}
  - {type: lamp, position: [-4.6, -2.6], margin: 0.3}
  - {type: sofa, position: [-2.2, -4.8], margin: 0.8}
  - {type: cat, position: [-1.0, -5.0], margin: 0.4}
