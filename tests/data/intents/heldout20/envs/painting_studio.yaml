# Held-out environment "painting_studio": an artist's loft with work in progress.
name: painting_studio
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: easel, position: [-3.4, -4.0], margin: 0.5}
  - {type: wet canvas, aliases: [canvas], position: [-3.2, -2.2], margin: 0.4}
  - {type: painter, aliases: [artist], position: [-1.6, -2.8], margin: 0.5}
  - {type: whippet, position: [-0.8, -0.4], margin: 0.4}
