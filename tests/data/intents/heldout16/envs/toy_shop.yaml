# Held-out environment "toy_shop": the aisles of a toy shop near the till.
name: toy_shop
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: train set, aliases: [model railway, model train], position: [-3.5, -2.4], margin: 0.5}
  - {type: shop assistant, aliases: [clerk, sales assistant], position: [-2.4, -3.6], margin: 0.5}
  - {type: block tower, aliases: [building blocks, tower of blocks], position: [-1.2, -0.4], margin: 0.4}
  - {type: claw machine, aliases: [crane game, grabber machine], position: [0.3, -1.0], margin: 0.5}
