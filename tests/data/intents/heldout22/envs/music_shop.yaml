# Held-out environment "music_shop": the sales floor and repair corner of a music shop.
name: music_shop
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: violin, aliases: [fiddle], position: [-3.5, -3.0], margin: 0.3}
  - {type: grand piano, aliases: [piano], position: [-1.5, -3.5], margin: 0.8}
  - {type: music stand, aliases: [sheet music stand], position: [-2.0, -1.5], margin: 0.3}
  - {type: luthier, aliases: [repairman], position: [0.0, -0.5], margin: 0.4}
