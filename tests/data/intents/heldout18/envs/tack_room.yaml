# Held-out environment "tack_room": the tack room of a riding stable.
name: tack_room
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: tack trunk, aliases: [trunk], position: [-3.5, -2.5], margin: 0.5}
  - {type: terrier, aliases: [jack russell], position: [-2.0, -4.0], margin: 0.4}
  - {type: stable hand, aliases: [groom, stablehand], position: [-1.0, -1.5], margin: 0.5}
  - {type: oil lantern, aliases: [lantern], position: [0.5, -1.5], margin: 0.3}
  - {type: tack trunk, aliases: [trunk], position: [-1.5, 0.2], margin: 0.5}
