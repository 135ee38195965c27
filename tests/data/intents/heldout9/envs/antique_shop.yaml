# Held-out environment "antique_shop": the crowded sales floor of an antique dealer.
name: antique_shop
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: rocking chair, aliases: [rocker], position: [-3.6, -2.8], margin: 0.5}
  - {type: porcelain doll, aliases: [doll, china doll], position: [-2.4, -4.0], margin: 0.4}
  - {type: grandfather clock, aliases: [clock, longcase clock], position: [-1.2, -1.8], margin: 0.5}
  - {type: shopkeeper, aliases: [shop owner, dealer], position: [0.4, -1.2], margin: 0.5}
  - {type: porcelain doll, aliases: [doll, china doll], position: [-0.8, 0.4], margin: 0.4}
