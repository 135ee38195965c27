# Held-out environment "florist_shop": the shop floor of a florist, between the cold room and the counter.
name: florist_shop
start: [0.0, -10.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [0.0, 0.0]
controller: {max_steps: 150}
obstacles:
  - {type: orchid, aliases: [orchids], position: [-1.1, -7.0], margin: 0.4}
  - {type: flower bucket, aliases: [bucket, pail], position: [1.2, -5.5], margin: 0.4}
  - {type: florist, position: [-1.2, -3.8], margin: 0.5}
  - {type: orchid, aliases: [orchids], position: [1.0, -2.2], margin: 0.4}
