# Held-out environment "wedding_hall": the floor of a wedding reception hall before the dancing starts.
name: wedding_hall
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 250}
obstacles:
  - {type: champagne tower, aliases: [champagne glasses, glass tower], position: [-3.7, -2.9], margin: 0.5}
  - {type: bride, position: [-2.3, -3.5], margin: 0.5}
  - {type: wedding cake, aliases: [cake], position: [-1.3, -0.3], margin: 0.5}
  - {type: dj booth, aliases: [dj table, dj stand, dj desk], position: [0.3, -1.2], margin: 0.6}
