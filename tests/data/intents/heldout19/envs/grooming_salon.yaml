# Held-out environment "grooming_salon": the bathing and drying room of a pet grooming salon.
name: grooming_salon
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: schnauzer, position: [-3.6, -3.0], margin: 0.4}
  - {type: groomer, aliases: [dog groomer], position: [-2.0, -4.0], margin: 0.5}
  - {type: blow dryer, aliases: [hair dryer, dryer], position: [-2.2, -1.6], margin: 0.4}
  - {type: shampoo shelf, aliases: [shampoo bottles], position: [-0.4, -1.8], margin: 0.5}
  - {type: schnauzer, position: [-0.6, 0.2], margin: 0.4}
