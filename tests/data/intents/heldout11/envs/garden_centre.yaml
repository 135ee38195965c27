# Held-out environment "garden_centre": an aisle of a garden centre, from the tills to the greenhouse.
name: garden_centre
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: terracotta pot, aliases: [clay pot, pot], position: [-3.5, -2.6], margin: 0.4}
  - {type: hen, aliases: [chicken], position: [-2.6, -4.0], margin: 0.4}
  - {type: gardener, position: [-1.0, -1.8], margin: 0.5}
  - {type: terracotta pot, aliases: [clay pot, pot], position: [-1.8, -0.2], margin: 0.4}
