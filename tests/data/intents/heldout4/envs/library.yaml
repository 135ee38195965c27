# Held-out environment "library": a reading room between the stacks.
name: library
start: [-6.0, -6.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [0.0, 0.0]
controller: {max_steps: 150}
obstacles:
  - {type: book cart, aliases: [trolley, book trolley], position: [-4.5, -3.2], margin: 0.5}
  - {type: librarian, aliases: [Margaret], position: [-2.8, -3.6], margin: 0.5}
  - {type: reading lamp, aliases: [lamp], position: [-3.4, -1.2], margin: 0.4}
  - {type: book cart, aliases: [trolley, book trolley], position: [-1.2, -2.6], margin: 0.5}
  - {type: reading lamp, aliases: [lamp], position: [-1.6, 0.6], margin: 0.4}
