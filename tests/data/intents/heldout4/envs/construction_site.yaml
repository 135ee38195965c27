# Held-out environment "construction_site": a building site with materials stacked around.
name: construction_site
start: [-7.0, -3.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: cement mixer, aliases: [mixer, concrete mixer], position: [-5.0, -1.5], margin: 0.6}
  - {type: brick pile, aliases: [bricks], position: [-4.0, -3.5], margin: 0.5}
  - {type: builder, aliases: [worker, Dave], position: [-2.5, -1.5], margin: 0.5}
  - {type: window pane, aliases: [pane, glass], position: [-1.0, 0.5], margin: 0.4}
  - {type: brick pile, aliases: [bricks], position: [-0.5, -1.8], margin: 0.5}
  - {type: window pane, aliases: [pane, glass], position: [-1.5, -0.8], margin: 0.4}
