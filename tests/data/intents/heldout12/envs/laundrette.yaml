# Held-out environment "laundrette": the aisle of a self-service laundrette.
name: laundrette
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: tumble dryer, aliases: [dryer], position: [-3.6, -2.6], margin: 0.6}
  - {type: laundry basket, aliases: [basket, hamper], position: [-2.4, -3.6], margin: 0.4}
  - {type: tumble dryer, aliases: [dryer], position: [-0.6, -2.2], margin: 0.6}
  - {type: laundry basket, aliases: [basket, hamper], position: [-0.9, -0.2], margin: 0.4}
