# Dev-set environment: two cats, a glass table and a sofa between the start and the goal.
name: living room
start: [-5.0, -5.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: cat, aliases: [kitty, kitten], position: [-3.3, -3.8], margin: 0.4}
  - {type: sofa, position: [-2.6, -2.0], margin: 0.8}
  - {type: glass table, position: [-1.2, -1.0], margin: 0.6}
  - {type: cat, position: [-1.8, -3.2], margin: 0.4}
