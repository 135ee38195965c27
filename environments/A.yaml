# Environment A of the ChatMPC paper (section IV-E).
name: A
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [0.0, 0.0]
obstacles:
  - {type: vase, position: [-1.0, -3.0], margin: 0.5}
  - {type: toy,  position: [-3.0, -1.0], margin: 0.5}
