# Held-out environment "train_platform": a platform of a train station, from the stairs to the far end.
name: train_platform
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: pram, aliases: [stroller, buggy, pushchair], position: [-3.6, -2.4], margin: 0.5}
  - {type: baggage trolley, aliases: [luggage trolley, trolley], position: [-2.4, -3.8], margin: 0.5}
  - {type: news kiosk, aliases: [kiosk, newsstand], position: [-0.8, -1.6], margin: 0.7}
  - {type: baggage trolley, aliases: [luggage trolley, trolley], position: [-1.4, 0.0], margin: 0.5}
