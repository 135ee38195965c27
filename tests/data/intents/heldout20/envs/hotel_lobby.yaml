# Held-out environment "hotel_lobby": the entrance hall of a hotel, from the doors to the lifts.
name: hotel_lobby
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: concierge, aliases: [receptionist], position: [-3.6, -2.8], margin: 0.5}
  - {type: flower arrangement, aliases: [bouquet, flowers], position: [-2.4, -3.8], margin: 0.4}
  - {type: dachshund, aliases: [sausage dog], position: [-1.6, -1.0], margin: 0.4}
  - {type: flower arrangement, aliases: [bouquet, flowers], position: [-0.6, -2.0], margin: 0.4}
  - {type: armchair, aliases: [easy chair], position: [0.2, -0.6], margin: 0.6}
