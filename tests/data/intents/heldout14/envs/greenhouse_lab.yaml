# Held-out environment "greenhouse_lab": the aisle of a research greenhouse with benches of plants.
name: greenhouse_lab
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: chameleon, aliases: [lizard], position: [-3.8, -3.3], margin: 0.3}
  - {type: bonsai, aliases: [bonsai tree], position: [-2.4, -2.9], margin: 0.4}
  - {type: researcher, aliases: [scientist], position: [-1.2, -1.5], margin: 0.5}
  - {type: irrigation pump, aliases: [pump, water pump], position: [-0.2, -0.9], margin: 0.5}
  - {type: bonsai, aliases: [bonsai tree], position: [0.1, 0.6], margin: 0.4}
