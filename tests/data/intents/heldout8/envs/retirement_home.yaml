# Held-out environment "retirement_home": the common room of a retirement home in the afternoon.
name: retirement_home
start: [-5.0, -5.0, 0.0, 0.0]   # x0 = [x1, x2, v1, v2]
goal: [1.0, 1.0]
controller: {max_steps: 150}
obstacles:
  - {type: resident, aliases: [senior, pensioner], position: [-3.4, -2.6], margin: 0.5}
  - {type: upright piano, aliases: [piano], position: [-2.4, -4.1], margin: 0.6}
  - {type: walking frame, aliases: [walker, zimmer frame], position: [-1.2, -1.6], margin: 0.4}
  - {type: birdcage, aliases: [bird cage, budgie cage], position: [-0.2, 0.2], margin: 0.4}
