# Held-out environment "train_platform": a railway platform while passengers wait for a train.
name: train_platform
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: pigeon, aliases: [bird], position: [-3.5, -3.0], margin: 0.3}
  - {type: suitcase, aliases: [luggage, bag], position: [-2.5, -2.0], margin: 0.4}
  - {type: ticket machine, aliases: [ticket kiosk], position: [-1.0, -1.8], margin: 0.6}
  - {type: conductor, aliases: [ticket inspector], position: [-0.5, 0.2], margin: 0.5}
