# Held-out environment "farm_barn": the aisle of a barn with livestock, a tractor and the milk churns.
name: farm_barn
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: cow, aliases: [heifer], position: [-3.5, -3.0], margin: 0.5}
  - {type: goat, aliases: [billy goat, nanny goat], position: [-2.0, -4.0], margin: 0.4}
  - {type: tractor, position: [-2.0, -1.5], margin: 0.7}
  - {type: milk churn, aliases: [churn, milk can], position: [-0.5, -2.0], margin: 0.4}
  - {type: goat, aliases: [billy goat, nanny goat], position: [0.0, 0.0], margin: 0.4}
