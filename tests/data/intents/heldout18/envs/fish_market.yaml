# Held-out environment "fish_market": the stalls and aisle of an early-morning fish market.
name: fish_market
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: fishmonger, aliases: [fish seller, monger], position: [-3.5, -2.5], margin: 0.5}
  - {type: fish crate, aliases: [crate], position: [-2.0, -4.0], margin: 0.4}
  - {type: crab tank, aliases: [crab aquarium], position: [-1.0, -1.5], margin: 0.5}
  - {type: fish crate, aliases: [crate], position: [-1.5, 0.2], margin: 0.4}
  - {type: weighing scale, aliases: [scale, scales], position: [0.5, -1.5], margin: 0.4}
