# Held-out environment "antique_shop": the crowded sales floor of an antique shop.
name: antique_shop
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: antique dealer, aliases: [dealer, owner], position: [-3.9, -2.8], margin: 0.5}
  - {type: pug, position: [-2.7, -3.8], margin: 0.4}
  - {type: suit of armor, aliases: [armor, armour, knight], position: [-1.3, -2.7], margin: 0.6}
  - {type: music box, aliases: [musical box], position: [-1.7, -0.6], margin: 0.4}
  - {type: music box, aliases: [musical box], position: [0.3, -0.4], margin: 0.4}
