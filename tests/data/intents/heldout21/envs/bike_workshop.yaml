# Held-out environment "bike_workshop": the floor of a bicycle repair shop.
name: bike_workshop
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: repair stand, aliases: [work stand, bike stand], position: [-3.5, -2.8], margin: 0.5}
  - {type: customer, position: [-2.4, -4.0], margin: 0.5}
  - {type: carbon frame, aliases: [frame], position: [-1.2, -1.6], margin: 0.4}
  - {type: customer, position: [-0.2, -2.6], margin: 0.5}
  - {type: parts washer, aliases: [solvent tank], position: [0.0, -0.5], margin: 0.5}
