# Held-out environment "pet_shop": the sales floor of a pet shop.
name: pet_shop
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: ferret, position: [-3.4, -3.8], margin: 0.4}
  - {type: goldfish bowl, aliases: [fishbowl, fish bowl], position: [-3.0, -1.8], margin: 0.4}
  - {type: puppy pen, aliases: [playpen, pen], position: [-1.4, -2.6], margin: 0.6}
  - {type: cashier, aliases: [clerk, shop assistant], position: [-0.6, -0.2], margin: 0.5}
  - {type: ferret, position: [0.6, -0.6], margin: 0.4}
