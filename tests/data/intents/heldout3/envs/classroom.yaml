# Held-out test environment test3: a school classroom with two students, a globe, a hamster cage and a projector cart.
name: classroom
start: [5.0, -6.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: student, aliases: [pupil, kid], position: [3.2, -4.9], margin: 0.5}
  - {type: globe, position: [3.6, -3.0], margin: 0.4}
  - {type: hamster cage, position: [1.8, -3.6], margin: 0.5}
  - {type: student, position: [1.2, -1.6], margin: 0.5}
  - {type: projector cart, aliases: [AV cart], position: [2.4, -1.2], margin: 0.5}
