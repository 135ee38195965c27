# Held-out environment "flower_stall": a stall at a morning flower market.
name: flower_stall
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: bouquet, aliases: [bunch of flowers], position: [-3.7, -2.8], margin: 0.4}
  - {type: market trader, aliases: [trader, stallholder], position: [-2.4, -3.9], margin: 0.5}
  - {type: hand cart, aliases: [handcart], position: [-1.3, -1.4], margin: 0.5}
  - {type: bouquet, aliases: [bunch of flowers], position: [-0.3, -2.5], margin: 0.4}
