# Held-out test environment test3: a restaurant dining room with two waiters, a wine rack, a dessert trolley and a coat stand.
name: restaurant
start: [-6.0, -6.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: waiter, aliases: [server, waitress], position: [-4.6, -3.9], margin: 0.5}
  - {type: wine rack, position: [-3.6, -4.8], margin: 0.6}
  - {type: dessert trolley, aliases: [cake cart], position: [-2.0, -2.9], margin: 0.5}
  - {type: waiter, position: [-1.7, -0.7], margin: 0.5}
  - {type: coat stand, position: [-0.6, -2.0], margin: 0.4}
