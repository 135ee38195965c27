# Held-out environment "print_shop": the production floor of a small print shop.
name: print_shop
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: paper cutter, aliases: [cutter], position: [-3.5, -2.5], margin: 0.5}
  - {type: letterpress, aliases: [printing press], position: [-2.0, -4.0], margin: 0.7}
  - {type: paper stack, aliases: [stack of paper], position: [-1.5, -1.5], margin: 0.4}
  - {type: typesetter, position: [0.5, -0.5], margin: 0.4}
  - {type: paper stack, aliases: [stack of paper], position: [-0.5, 0.5], margin: 0.4}
