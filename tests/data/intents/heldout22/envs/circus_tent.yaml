# Held-out environment "circus_tent": the ring and practice floor of a circus training tent.
name: circus_tent
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: elephant, position: [-3.0, -4.0], margin: 0.7}
  - {type: stilt walker, aliases: [stilt performer], position: [-3.5, -2.0], margin: 0.4}
  - {type: unicycle, position: [-1.5, -2.5], margin: 0.3}
  - {type: clown, position: [-0.5, -0.5], margin: 0.4}
  - {type: unicycle, position: [0.5, -1.0], margin: 0.3}
