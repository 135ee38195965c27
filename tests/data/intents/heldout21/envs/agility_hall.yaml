# Held-out environment "agility_hall": the training ring of a dog agility club.
name: agility_hall
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: border collie, aliases: [collie], position: [-3.8, -3.0], margin: 0.4}
  - {type: hurdle, aliases: [jump, bar jump], position: [-2.6, -4.0], margin: 0.4}
  - {type: dog handler, aliases: [handler], position: [-1.5, -1.0], margin: 0.5}
  - {type: border collie, aliases: [collie], position: [-0.6, -2.0], margin: 0.4}
  - {type: agility tunnel, aliases: [tunnel], position: [0.2, -0.4], margin: 0.5}
