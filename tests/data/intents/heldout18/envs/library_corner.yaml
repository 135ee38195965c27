# Held-out environment "library_corner": the children's corner of a public library at story time.
name: library_corner
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: beanbag, aliases: [bean bag, beanbag chair], position: [-3.5, -2.5], margin: 0.4}
  - {type: storyteller, aliases: [story reader], position: [-2.0, -4.0], margin: 0.5}
  - {type: gerbil, position: [-1.0, -1.5], margin: 0.3}
  - {type: puppet theater, aliases: [puppet theatre, puppet stage], position: [0.5, -1.5], margin: 0.6}
  - {type: beanbag, aliases: [bean bag, beanbag chair], position: [-1.5, 0.2], margin: 0.4}
