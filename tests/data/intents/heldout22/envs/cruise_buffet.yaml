# Held-out environment "cruise_buffet": the lido-deck buffet restaurant of a cruise ship.
name: cruise_buffet
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: chocolate fountain, aliases: [fondue fountain], position: [-3.5, -2.5], margin: 0.5}
  - {type: steward, aliases: [cabin steward], position: [-2.0, -4.0], margin: 0.4}
  - {type: salad bar, aliases: [salad counter], position: [-1.0, -1.5], margin: 0.6}
  - {type: steward, aliases: [cabin steward], position: [0.5, -1.0], margin: 0.4}
