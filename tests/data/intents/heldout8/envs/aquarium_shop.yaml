# Held-out environment "aquarium_shop": the sales floor of a shop selling fish and reptiles.
name: aquarium_shop
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: terrarium, aliases: [vivarium], position: [-3.6, -2.7], margin: 0.5}
  - {type: snake, aliases: [python], position: [-2.3, -3.9], margin: 0.4}
  - {type: iguana, aliases: [lizard], position: [-1.3, -1.3], margin: 0.4}
  - {type: gravel sack, aliases: [sack of gravel, gravel bag], position: [0.3, -1.6], margin: 0.5}
  - {type: terrarium, aliases: [vivarium], position: [-1.0, 0.5], margin: 0.5}
