# Environment B of the ChatMPC paper (section IV-E).
name: B
start: [0.0, -10.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [0.0, 0.0]
obstacles:
  - {type: vase, position: [-1.0, -4.0], margin: 0.5}
  - {type: vase, position: [-1.0, -2.0], margin: 0.5}
  - {type: toy,  position: [1.5, -3.0], margin: 0.5}
