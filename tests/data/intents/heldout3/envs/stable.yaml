# Held-out test environment test3: a horse stable with two horses, two hay bales, a water trough and a saddle rack.
name: stable
start: [0.0, -10.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: horse, aliases: [mare, pony], position: [-1.2, -7.5], margin: 0.8}
  - {type: hay bale, aliases: [straw bale], position: [1.3, -6.0], margin: 0.6}
  - {type: water trough, position: [-1.0, -4.2], margin: 0.6}
  - {type: horse, position: [1.4, -2.8], margin: 0.8}
  - {type: saddle rack, position: [-1.1, -1.6], margin: 0.5}
  - {type: hay bale, position: [1.0, -0.9], margin: 0.4}
