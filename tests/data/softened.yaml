# A room of the study's generator (random-013, seed 0) where, at aquarium 0.8, cat 0.283 and
# glass table 0.447, no plan keeps every barrier rate for eight steps (tests/test_softened_steps.py).
name: random-013
start: [-5.556, 6.107, 0, 0]
goal: [0, 0]
obstacles:
  - {type: glass table, position: [-1.148, 3.744], margin: 0.377}
  - {type: cat, position: [-4.071, 3.382], margin: 0.711}
  - {type: aquarium, position: [-1.306, 2.358], margin: 0.617}
  - {type: cat, position: [-2.23, 0.967], margin: 0.318}
personalization:
  gamma0: {glass table: 0.4, cat: 0.4, aquarium: 0.4}
