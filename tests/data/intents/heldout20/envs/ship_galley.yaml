# Held-out environment "ship_galley": the kitchen below deck of a cargo ship.
name: ship_galley
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: potato sack, aliases: [sack of potatoes], position: [-3.8, -2.6], margin: 0.5}
  - {type: galley cook, aliases: [cook], position: [-2.6, -3.6], margin: 0.5}
  - {type: deep fryer, aliases: [fryer], position: [-1.2, -1.4], margin: 0.5}
  - {type: potato sack, aliases: [sack of potatoes], position: [0.1, -0.7], margin: 0.5}
