# Held-out environment "observatory": the dome floor of a small public observatory at night.
name: observatory
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: telescope, aliases: [scope], position: [-3.5, -2.9], margin: 0.6}
  - {type: astronomer, aliases: [stargazer], position: [-2.7, -4.2], margin: 0.5}
  - {type: space heater, aliases: [heater], position: [-1.4, -1.5], margin: 0.4}
  - {type: tripod, position: [-0.2, 0.1], margin: 0.4}
  - {type: telescope, aliases: [scope], position: [0.4, -1.2], margin: 0.6}
