# Held-out environment "climbing_gym": the bouldering floor of an indoor climbing gym.
name: climbing_gym
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: climber, aliases: [boulderer], position: [-3.7, -2.9], margin: 0.5}
  - {type: route setter, aliases: [setter], position: [-2.3, -3.4], margin: 0.5}
  - {type: chalk bucket, aliases: [chalk bag, chalk], position: [-1.6, -0.8], margin: 0.4}
  - {type: kettlebell, aliases: [kettle bell], position: [-0.3, -1.3], margin: 0.4}
  - {type: climber, aliases: [boulderer], position: [0.4, 0.1], margin: 0.5}
