# Held-out environment "chem_lab": a chemistry teaching laboratory between classes.
name: chem_lab
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: beaker rack, aliases: [beakers], position: [-3.6, -2.7], margin: 0.4}
  - {type: acid cabinet, aliases: [acid cupboard], position: [-2.5, -4.0], margin: 0.6}
  - {type: lab demonstrator, aliases: [demonstrator], position: [-1.3, -1.5], margin: 0.5}
  - {type: beaker rack, aliases: [beakers], position: [-0.4, -2.6], margin: 0.4}
  - {type: safety shower, aliases: [emergency shower], position: [0.1, -0.3], margin: 0.5}
