# Held-out environment "rehearsal_room": a band's music rehearsal room with its gear set up.
name: rehearsal_room
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: drum kit, aliases: [drums], position: [-3.2, -4.2], margin: 0.6}
  - {type: amplifier, aliases: [amp], position: [-3.0, -2.2], margin: 0.4}
  - {type: cello, position: [-1.2, -2.0], margin: 0.4}
  - {type: singer, aliases: [vocalist], position: [-0.8, 0.0], margin: 0.5}
  - {type: amplifier, aliases: [amp], position: [0.6, -0.8], margin: 0.4}
