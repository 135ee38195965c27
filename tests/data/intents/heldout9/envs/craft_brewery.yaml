# Held-out environment "craft_brewery": the brewhouse floor of a small craft brewery.
name: craft_brewery
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: fermentation tank, aliases: [fermenter, tank], position: [-3.5, -2.6], margin: 0.6}
  - {type: keg, aliases: [beer keg, barrel], position: [-2.6, -4.2], margin: 0.4}
  - {type: brewer, aliases: [brewmaster], position: [-1.2, -1.6], margin: 0.5}
  - {type: bottling machine, aliases: [bottling line, filler], position: [0.3, -1.0], margin: 0.5}
  - {type: keg, aliases: [beer keg, barrel], position: [-0.3, 0.3], margin: 0.4}
