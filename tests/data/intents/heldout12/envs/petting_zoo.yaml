# Held-out environment "petting_zoo": the paddock path of a children's petting zoo.
name: petting_zoo
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: llama, position: [-3.0, -4.2], margin: 0.6}
  - {type: piglet, aliases: [pig], position: [-3.2, -2.2], margin: 0.4}
  - {type: zookeeper, aliases: [keeper], position: [-1.2, -2.4], margin: 0.5}
  - {type: piglet, aliases: [pig], position: [-0.6, -0.3], margin: 0.4}
