# Held-out environment "pottery_studio": a ceramics workshop with wheels, a kiln and shelves of drying pots.
name: pottery_studio
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: pottery wheel, aliases: [potter's wheel, wheel], position: [-3.5, -3.0], margin: 0.5}
  - {type: drying rack, aliases: [rack], position: [-1.5, -3.5], margin: 0.5}
  - {type: kiln, aliases: [oven], position: [-2.5, -1.0], margin: 0.6}
  - {type: potter, aliases: [ceramicist], position: [-0.5, -1.0], margin: 0.5}
