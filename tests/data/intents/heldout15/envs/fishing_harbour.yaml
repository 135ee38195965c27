# Held-out environment "fishing_harbour": the quay of a small fishing harbour after the boats came in.
name: fishing_harbour
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: lobster pot, aliases: [lobster trap, creel], position: [-3.8, -3.0], margin: 0.4}
  - {type: fisherman, aliases: [fisher, angler], position: [-2.5, -3.9], margin: 0.5}
  - {type: pelican, position: [-1.6, -1.4], margin: 0.5}
  - {type: lobster pot, aliases: [lobster trap, creel], position: [0.0, -1.0], margin: 0.4}
