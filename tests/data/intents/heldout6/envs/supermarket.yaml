# Held-out environment "supermarket": an aisle of a supermarket near the frozen food.
name: supermarket
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: shopping cart, aliases: [trolley, cart], position: [-3.6, -3.0], margin: 0.5}
  - {type: egg display, aliases: [eggs], position: [-2.4, -1.6], margin: 0.4}
  - {type: freezer chest, aliases: [freezer, chest freezer], position: [-1.2, -2.6], margin: 0.6}
  - {type: shopper, aliases: [customer], position: [-0.6, 0.0], margin: 0.5}
