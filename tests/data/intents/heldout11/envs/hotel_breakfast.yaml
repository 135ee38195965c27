# Held-out environment "hotel_breakfast": the breakfast room of a hotel, between the door and the window tables.
name: hotel_breakfast
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: chef, aliases: [cook], position: [-3.8, -2.6], margin: 0.5}
  - {type: coffee urn, aliases: [urn], position: [-2.4, -3.6], margin: 0.4}
  - {type: buffet table, aliases: [buffet], position: [-0.8, -2.0], margin: 0.6}
  - {type: toaster, position: [-1.6, -0.2], margin: 0.4}
