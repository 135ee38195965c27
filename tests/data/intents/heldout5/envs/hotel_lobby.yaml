# Held-out environment "hotel_lobby": the entrance hall of a hotel, from the revolving door to the lifts.
name: hotel_lobby
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: bellhop, aliases: [bellboy, porter], position: [-3.5, -2.5], margin: 0.5}
  - {type: suitcase, aliases: [luggage, bag], position: [-2.0, -4.0], margin: 0.4}
  - {type: floor mirror, aliases: [mirror, standing mirror], position: [-1.0, -1.5], margin: 0.5}
  - {type: suitcase, aliases: [luggage, bag], position: [0.5, -0.5], margin: 0.4}
