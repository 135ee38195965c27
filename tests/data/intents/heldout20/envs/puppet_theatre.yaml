# Held-out environment "puppet_theatre": the stage and front rows of a small puppet theatre.
name: puppet_theatre
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: marionette, aliases: [string puppet], position: [-3.8, -3.0], margin: 0.4}
  - {type: folding chair, aliases: [chair], position: [-2.6, -4.0], margin: 0.4}
  - {type: puppeteer, position: [-1.8, -1.6], margin: 0.5}
  - {type: marionette, aliases: [string puppet], position: [-0.6, -2.4], margin: 0.4}
  - {type: prop trunk, aliases: [trunk], position: [0.0, -0.4], margin: 0.6}
