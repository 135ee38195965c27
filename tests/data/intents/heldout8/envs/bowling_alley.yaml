# Held-out environment "bowling_alley": the approach area behind the lanes of a bowling alley.
name: bowling_alley
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: bowler, aliases: [player], position: [-3.5, -2.6], margin: 0.5}
  - {type: ball rack, aliases: [ball stand], position: [-2.2, -3.8], margin: 0.5}
  - {type: arcade cabinet, aliases: [arcade machine, arcade game], position: [-0.6, -1.8], margin: 0.6}
  - {type: bowler, aliases: [player], position: [-1.4, 0.2], margin: 0.5}
