# Held-out environment "clock_museum": a gallery in a museum of clocks.
name: clock_museum
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: cuckoo clock, aliases: [cuckoo], position: [-3.6, -2.6], margin: 0.4}
  - {type: hourglass, aliases: [sand timer], position: [-2.5, -4.0], margin: 0.3}
  - {type: curator, position: [-1.4, -1.3], margin: 0.5}
  - {type: bronze bell, aliases: [bell], position: [-0.3, -2.4], margin: 0.6}
  - {type: hourglass, aliases: [sand timer], position: [0.3, -0.2], margin: 0.3}
