# Held-out environment "bike_repair_shop": the workshop floor of a bicycle repair shop.
name: bike_repair_shop
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: mechanic, aliases: [repairman, bike mechanic], position: [-3.0, -3.5], margin: 0.5}
  - {type: tool chest, aliases: [toolbox, tool cabinet], position: [-3.5, -1.5], margin: 0.5}
  - {type: air compressor, aliases: [compressor], position: [-1.5, -2.0], margin: 0.4}
  - {type: tool chest, aliases: [toolbox, tool cabinet], position: [0.0, -1.0], margin: 0.5}
