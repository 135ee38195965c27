# Held-out environment "botanical_glasshouse": the tropical house of a botanical garden.
name: botanical_glasshouse
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: palm tree, aliases: [palm], position: [-3.5, -2.5], margin: 0.5}
  - {type: koi pond, aliases: [pond], position: [-1.8, -3.9], margin: 0.6}
  - {type: botanist, position: [-1.2, -1.6], margin: 0.5}
  - {type: sprinkler, position: [-2.7, -0.6], margin: 0.3}
  - {type: palm tree, aliases: [palm], position: [0.2, -1.3], margin: 0.5}
