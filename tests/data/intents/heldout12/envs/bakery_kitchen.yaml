# Held-out environment "bakery_kitchen": the back kitchen of a bakery before opening.
name: bakery_kitchen
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: baker, aliases: [pastry chef], position: [-3.8, -2.8], margin: 0.5}
  - {type: flour sack, aliases: [flour bag, sack of flour], position: [-2.5, -3.8], margin: 0.4}
  - {type: dough mixer, aliases: [mixer], position: [-1.0, -1.8], margin: 0.6}
  - {type: flour sack, aliases: [flour bag, sack of flour], position: [0.2, -0.8], margin: 0.4}
