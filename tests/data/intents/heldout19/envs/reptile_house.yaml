# Held-out environment "reptile_house": the reptile house of a petting zoo.
name: reptile_house
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: bearded dragon, aliases: [beardie, dragon], position: [-3.7, -2.8], margin: 0.4}
  - {type: reptile handler, aliases: [handler], position: [-2.5, -4.0], margin: 0.5}
  - {type: heat lamp, aliases: [basking lamp], position: [-1.6, -1.4], margin: 0.4}
  - {type: ball python, aliases: [python], position: [-0.2, -1.9], margin: 0.4}
  - {type: bearded dragon, aliases: [beardie, dragon], position: [-0.9, 0.3], margin: 0.4}
