# Held-out environment "farmers_market": an open-air market with stalls along the aisle.
name: farmers_market
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: duck, aliases: [ducks, duckling], position: [-3.8, -3.0], margin: 0.4}
  - {type: vendor, aliases: [stallholder, seller, stall keeper], position: [-2.5, -3.5], margin: 0.5}
  - {type: pumpkin stack, aliases: [pumpkins, pumpkin pile], position: [-1.5, -0.5], margin: 0.6}
  - {type: jam display, aliases: [jam jars, jam stand], position: [0.0, -1.0], margin: 0.5}
