# Held-out environment "cinema_foyer": the foyer of a cinema between the ticket desk and screen one.
name: cinema_foyer
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: popcorn machine, aliases: [popcorn maker], position: [-3.4, -2.4], margin: 0.5}
  - {type: usher, position: [-1.8, -3.6], margin: 0.5}
  - {type: cardboard standee, aliases: [standee, cutout], position: [-2.4, -0.6], margin: 0.4}
  - {type: cardboard standee, aliases: [standee, cutout], position: [-0.2, -1.8], margin: 0.4}
