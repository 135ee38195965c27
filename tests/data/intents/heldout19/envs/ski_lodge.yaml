# Held-out environment "ski_lodge": the rental counter and boot room of a ski rental lodge.
name: ski_lodge
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: ski rack, aliases: [rack of skis], position: [-3.8, -2.6], margin: 0.5}
  - {type: snowboarder, aliases: [boarder], position: [-2.4, -3.9], margin: 0.5}
  - {type: boot dryer, aliases: [boot warmer], position: [-1.3, -1.0], margin: 0.4}
  - {type: saint bernard, aliases: [st bernard], position: [0.4, -1.6], margin: 0.5}
  - {type: ski rack, aliases: [rack of skis], position: [-0.8, 0.5], margin: 0.5}
