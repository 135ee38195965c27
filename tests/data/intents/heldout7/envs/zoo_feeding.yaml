# Held-out environment "zoo_feeding": the keepers' feeding area behind the enclosures of a zoo.
name: zoo_feeding
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 250}
obstacles:
  - {type: penguin, position: [-3.4, -4.2], margin: 0.4}
  - {type: feed bucket, aliases: [bucket, feed pail], position: [-3.0, -2.2], margin: 0.4}
  - {type: tortoise, aliases: [turtle], position: [-1.4, -2.0], margin: 0.5}
  - {type: penguin, position: [-0.4, 0.4], margin: 0.4}
