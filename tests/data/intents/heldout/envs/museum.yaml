# Held-out test environment: a museum gallery with two sculptures, a display case and a guard.
name: museum
start: [4.0, -5.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: sculpture, aliases: [statue], position: [3.0, -3.4], margin: 0.7}
  - {type: display case, aliases: [showcase], position: [1.8, -3.0], margin: 0.5}
  - {type: guard, aliases: [security guard], position: [2.2, -1.6], margin: 0.5}
  - {type: sculpture, position: [0.8, -1.4], margin: 0.6}
