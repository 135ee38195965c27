# Held-out test environment test3: a greenhouse with two seedling trays, a cactus, a beehive and a compost bin.
name: greenhouse
start: [0.0, -8.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: seedling tray, aliases: [seed tray], position: [-1.0, -6.2], margin: 0.5}
  - {type: cactus, position: [1.1, -5.0], margin: 0.4}
  - {type: beehive, aliases: [hive, bees], position: [-1.3, -3.2], margin: 0.7}
  - {type: compost bin, aliases: [compost heap], position: [1.2, -2.2], margin: 0.6}
  - {type: seedling tray, position: [-0.9, -1.0], margin: 0.4}
