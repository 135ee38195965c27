# Held-out environment "mountain_hut": the common room of a mountain hut.
name: mountain_hut
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: hiker, aliases: [walker, climber], position: [-3.5, -2.8], margin: 0.4}
  - {type: open fireplace, aliases: [fireplace, hearth, fire], position: [-1.8, -2.6], margin: 0.6}
  - {type: rucksack, aliases: [backpack, pack], position: [-2.4, -0.9], margin: 0.4}
  - {type: hiker, aliases: [walker, climber], position: [-0.2, -0.6], margin: 0.4}
